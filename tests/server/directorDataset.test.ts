// The director dataset tool (src/server/directorDataset.ts) stops, as it did when a policy threw,
// when a learned policy fails and the session hands its role to the reference controller: rows
// recorded from then on would not come from the learned policy's states.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { ACTION_SIZE } from '../../src/env/actions';
import { CATCH_OBS_SIZE, THROW_OBS_SIZE } from '../../src/env/observations';
import { fixtureMetadata, linearTanhModel, nanModel } from '../browser/onnxFixture';

describe('directorDataset', () => {
  it('exits 1 naming the pattern and the failed policy, writing no dataset', () => {
    const dir = mkdtempSync(join(tmpdir(), 'cascade-director-dataset-'));
    try {
      writeFileSync(join(dir, 'catch.onnx'), nanModel(CATCH_OBS_SIZE, ACTION_SIZE));
      writeFileSync(join(dir, 'throw.onnx'), linearTanhModel(THROW_OBS_SIZE, ACTION_SIZE, 2));
      for (const role of ['catch', 'throw'] as const)
        writeFileSync(join(dir, `${role}.json`), JSON.stringify(fixtureMetadata(role)));
      const out = join(dir, 'catch.labels');
      const args = ['--out-catch', out, '--policies', dir, '--patterns', '1', '--period', '1'];
      // Seed 2 draws the pattern 3 (seed 1 one in which the catch policy is not asked in 1 s).
      args.push('--max-throw', '3', '--seconds', '1', '--seed', '2');
      const r = spawnSync('npx', ['tsx', 'src/server/directorDataset.ts', ...args], {
        encoding: 'utf8',
        timeout: 60_000,
      });
      expect(r.status).toBe(1);
      expect(r.stderr).toMatch(
        /^directorDataset: \d: The catch policy stopped working at .*learned:catch: the model produced NaN/m,
      );
      expect(existsSync(out)).toBe(false);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
