// `npm run -s cli -- spec` writes the env spec and `spec --check` exits 1 with a clear message
// when the file is stale or missing, or one line when the path cannot be written or read (run as a
// separate process, as CI does).
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { envSpecText } from '../../src/env';

function cli(args: string[]): { code: number; stderr: string } {
  try {
    execFileSync('npx', ['tsx', 'src/cli/main.ts', ...args], { stdio: 'pipe', encoding: 'utf8' });
    return { code: 0, stderr: '' };
  } catch (err) {
    const e = err as { status: number; stderr: string };
    return { code: e.status, stderr: e.stderr };
  }
}

describe('cli spec', () => {
  it('writes the spec, accepts it, and rejects a stale or missing file with a message', () => {
    const dir = mkdtempSync(join(tmpdir(), 'cascade-spec-'));
    const path = join(dir, 'env-spec.json');
    expect(cli(['spec', '--out', path]).code).toBe(0);
    expect(readFileSync(path, 'utf8')).toBe(envSpecText());
    expect(cli(['spec', '--check', '--out', path]).code).toBe(0);
    writeFileSync(path, envSpecText().replace('"dtS": 0.01', '"dtS": 0.02'));
    const stale = cli(['spec', '--check', '--out', path]);
    expect(stale.code).toBe(1);
    expect(stale.stderr).toMatch(/is stale: .*Run `npm run -s cli -- spec`/s);
    const missing = cli(['spec', '--check', '--out', join(dir, 'nope.json')]);
    expect(missing.code).toBe(1);
    expect(missing.stderr).toMatch(/is missing/);
    expect(cli(['spec', 'extra']).code).toBe(2);
  }, 60_000);

  it('says in one line when the path cannot be written or read, exit 1', () => {
    const dir = mkdtempSync(join(tmpdir(), 'cascade-spec-'));
    const nowhere = join(dir, 'no-such-dir', 'x.json');
    const write = cli(['spec', '--out', nowhere]);
    expect(write.code).toBe(1);
    expect(write.stderr).toBe(
      `cascade spec: cannot write ${nowhere}: ENOENT: no such file or directory, open '${nowhere}'\n`,
    );
    const read = cli(['spec', '--check', '--out', dir]);
    expect(read.code).toBe(1);
    expect(read.stderr).toMatch(
      /^cascade spec: cannot read .*: EISDIR: illegal operation on a directory, read\n$/,
    );
  }, 60_000);
});
