// `bench --policies DIR`: a folder asked for by name must load (no quiet fallback to the
// reference controller, which the default folder still gets when it has no policies).
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

describe('bench --policies', () => {
  it('stops with one line naming the missing file, before any benchmark', () => {
    const dir = mkdtempSync(join(tmpdir(), 'cascade-bench-'));
    try {
      const r = spawnSync('npx', ['tsx', 'src/cli/main.ts', 'bench', '--policies', dir, '--json'], {
        encoding: 'utf8',
        timeout: 60_000,
      });
      expect(r.status).toBe(1);
      const message = `no learned catch policy: ${join(dir, 'catch.onnx')} is missing`;
      // --json: the one line on stdout is the error object (docs/design.md, "Command line").
      expect(r.stdout).toBe(
        JSON.stringify({ error: { code: 'no-policy', message, flag: null } }) + '\n',
      );
      expect(r.stderr.trim()).toBe(`cascade bench: ${message}`);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
