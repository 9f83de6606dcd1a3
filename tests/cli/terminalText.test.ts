// The command line echoes user input (patterns, option values, paths) in its messages: control
// characters in it are shown, not obeyed (src/cli/terminalText.ts). Unit cases, then the CLI.
import { spawnSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';
import { jsonLine, terminalSafe } from '../../src/cli/terminalText';

const ESC = '\x1b';

function cli(args: string[]) {
  const r = spawnSync('npx', ['tsx', 'src/cli/main.ts', ...args], {
    encoding: 'utf8',
    timeout: 60_000,
  });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

describe('terminalSafe', () => {
  it('shows C0 controls as one Control Picture each, keeping tab and newline', () => {
    expect(terminalSafe(`5${ESC}[31m31\r\t\n\x07\x7f`)).toBe('5␛[31m31␍\t\n␇␡');
  });

  it('replaces C1 controls and bidi overrides', () => {
    expect(terminalSafe('a\u009b2Jb\u202ec')).toBe('a\ufffd2Jb\ufffdc');
  });

  it('leaves ordinary text alone', () => {
    expect(terminalSafe('531: valid “async”, 3 balls ✓')).toBe('531: valid “async”, 3 balls ✓');
  });
});

describe('jsonLine', () => {
  it('escapes what JSON.stringify leaves raw, and stays the same JSON', () => {
    const value = { input: `5\u009b31${ESC}` };
    const line = jsonLine(value);
    expect(line).toBe('{"input":"5\\u009b31\\u001b"}');
    expect(JSON.parse(line)).toEqual(value);
  });
});

describe('the command line', () => {
  it('does not pass an escape sequence from a pattern or an option value to the terminal', () => {
    const bad = cli(['siteswap', `5${ESC}[2J31`]);
    expect(bad.code).toBe(1);
    expect(bad.stderr).not.toContain(ESC);
    expect(bad.stderr).toMatch(/^5␛\[2J31: not a valid siteswap/);
    const option = cli(['juggle', '3', '--controller', `${ESC}]0;title\x07`]);
    expect(option.code).toBe(2);
    expect(option.stderr).not.toContain(ESC);
    expect(option.stderr).not.toContain('\x07');
    expect(option.stderr).toMatch(/--controller must be learned or reference, got "␛\]0;title␇"/);
    const json = cli(['siteswap', '5\u009b31', '--json']);
    expect(json.stdout).not.toContain('\u009b');
    expect(JSON.parse(json.stdout).input).toBe('5\u009b31');
  });
});
