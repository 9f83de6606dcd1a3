// `cli evaluate` as a process: the JSON contract on the shipped catch policy, and clear refusals
// (bad arguments, a model trained on another env spec, a missing model).
import { spawnSync } from 'node:child_process';
import { copyFileSync, mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = join(__dirname, '..', '..');

function cli(...args: string[]) {
  const r = spawnSync(process.execPath, ['--import', 'tsx', 'src/cli/main.ts', ...args], {
    cwd: ROOT,
    encoding: 'utf8',
    timeout: 120_000,
  });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

describe('cli evaluate', () => {
  it('runs the shipped catch policy on fresh episodes and prints one JSON line', () => {
    const r = cli('evaluate', 'catch', '--episodes', '24', '--seed', '5', '--json');
    expect(r.code).toBe(0);
    const lines = r.stdout.trim().split('\n');
    expect(lines).toHaveLength(1);
    const out = JSON.parse(lines[0]);
    expect(out).toMatchObject({ policy: 'policies/catch.onnx', episodes: 24, seed: 5 });
    expect(out.successRate).toBeGreaterThanOrEqual(0);
    expect(out.successRate).toBeLessThanOrEqual(1);
    expect(Object.keys(out.catchHeightError).sort()).toEqual(['max', 'mean']);
    const byValueEpisodes = Object.values(out.byValue as Record<string, { episodes: number }>);
    expect(byValueEpisodes.reduce((s, v) => s + v.episodes, 0)).toBe(24);
  });

  it('refuses a model trained on another env spec', () => {
    const dir = mkdtempSync(join(tmpdir(), 'cascade-eval-'));
    copyFileSync(join(ROOT, 'policies', 'catch.onnx'), join(dir, 'catch.onnx'));
    const meta = JSON.parse(readFileSync(join(ROOT, 'policies', 'catch.json'), 'utf8'));
    meta.envSpecHash = '0'.repeat(64);
    writeFileSync(join(dir, 'catch.json'), JSON.stringify(meta));
    const r = cli('evaluate', 'catch', '--episodes', '2', '--policy-dir', dir, '--json');
    expect(r.code).toBe(1);
    // --json: the one line on stdout is the error object; the message is on stderr too.
    expect(JSON.parse(r.stdout)).toEqual({
      error: {
        code: 'policy-refused',
        message: expect.stringMatching(/trained on env spec 0{64}, this build runs [0-9a-f]{64}/),
        flag: null,
      },
    });
    expect(r.stdout.trim().split('\n')).toHaveLength(1);
    expect(r.stderr).toMatch(/trained on env spec 0{64}, this build runs [0-9a-f]{64}/);
  });

  it.each([
    [['evaluate'], /which policy\? give catch or throw/],
    [['evaluate', 'juggle'], /expected one of catch, throw; got "juggle"/],
    [
      ['evaluate', 'catch', '--episodes', '0'],
      /--episodes must be a whole number from 1 to 100000, got 0/,
    ],
  ])('rejects %j with exit 2', (args, message) => {
    const r = cli(...args);
    expect(r.code).toBe(2);
    expect(r.stderr).toMatch(message);
    expect(r.stderr).not.toMatch(/at .*\.ts:\d+/);
  });

  it('says which file cannot be read, and why, without a stack trace', () => {
    const dir = mkdtempSync(join(tmpdir(), 'cascade-eval-'));
    mkdirSync(join(dir, 'catch.onnx')); // there, but a folder: unreadable as a file, even for root
    writeFileSync(join(dir, 'catch.json'), '{}');
    const r = cli('evaluate', 'catch', '--policy-dir', dir);
    expect(r.code).toBe(1);
    expect(r.stderr).toBe(
      `cascade evaluate: ${join(dir, 'catch.onnx')} cannot be read (EISDIR: illegal operation on a directory, read)\n`,
    );
  });

  it('says which file is missing', () => {
    const dir = mkdtempSync(join(tmpdir(), 'cascade-eval-'));
    const r = cli('evaluate', 'throw', '--policy-dir', dir);
    expect(r.code).toBe(1);
    expect(r.stderr).toMatch(/throw\.onnx not found/);
    expect(r.stdout).toBe('');
    const json = cli('evaluate', 'throw', '--policy-dir', dir, '--json');
    expect(json.code).toBe(1);
    expect(JSON.parse(json.stdout)).toMatchObject({
      error: { code: 'no-policy', message: expect.stringMatching(/throw\.onnx not found/) },
    });
  });
});
