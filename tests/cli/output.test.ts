// Where the CLI writes, as a user running it sees (docs/design.md, "Command line"): without --json
// the report is on stdout, stderr holds errors and progress, and a reader that goes away (`| head`)
// ends the command quietly with exit 0, not with an EPIPE stack trace.
import { spawn, spawnSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';

const ROOT = new URL('../..', import.meta.url).pathname;

function cli(...args: string[]) {
  const r = spawnSync('npx', ['tsx', 'src/cli/main.ts', ...args], { encoding: 'utf8', cwd: ROOT });
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}

describe('cli output streams', () => {
  it('puts the human report on stdout and leaves stderr empty', () => {
    const r = cli('juggle', '3', '--seconds', '1', '--controller', 'reference');
    expect(r.code).toBe(0);
    expect(r.stdout).toMatch(/^3: SUSTAINED \(reference controller; human noise ×1, seed 0\)\n/);
    expect(r.stderr).toBe('');
  }, 60_000);

  it('prints asked-for help on stdout (exit 0), the usage after a mistake on stderr (exit 2)', () => {
    const help = cli('--help');
    expect(help.code).toBe(0);
    expect(help.stdout).toMatch(/^usage: npm run -s cli -- <command>/);
    expect(help.stderr).toBe('');
    const none = cli();
    expect(none.code).toBe(2);
    expect(none.stdout).toBe('');
    expect(none.stderr).toMatch(/^usage: npm run -s cli -- <command>/);
  }, 60_000);

  it('ends quietly with exit 0 when the reader of stdout goes away', async () => {
    // Far more than a pipe holds (~500 kB), so writes go on after the reader has closed its end.
    const args = ['generate', '--balls', '9', '--max', '15', '--period', '9', '--limit', '50000'];
    const child = spawn('npx', ['tsx', 'src/cli/main.ts', ...args], { cwd: ROOT });
    let stderr = '';
    let firstLine = '';
    child.stderr.setEncoding('utf8');
    child.stderr.on('data', (s: string) => (stderr += s));
    child.stdout.once('data', (chunk: Buffer) => {
      firstLine = chunk.toString('utf8').split('\n')[0];
      child.stdout.destroy(); // what `| head -1` does once it has its line
    });
    const code = await new Promise<number | null>((done) => child.on('close', done));
    expect(firstLine).toMatch(/^[0-9a-f]{9}$/);
    expect(stderr).not.toMatch(/EPIPE/);
    expect(stderr).not.toMatch(/\n\s+at /);
    expect(stderr).toBe('');
    expect(code).toBe(0);
  }, 60_000);
});
