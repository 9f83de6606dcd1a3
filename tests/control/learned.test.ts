// The committed learned policies (policies/*.onnx through onnxruntime-web) juggling in the full
// scene: `3` and `531` for 20 s without a drop. Skipped, visibly, while no policy is committed.
import { existsSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { judgeJuggle } from '../../src/control/verdictRun';
import { loadPolicyFolder } from '../../src/cli/policyFolder';

const HAVE_POLICIES = existsSync('policies/catch.onnx') && existsSync('policies/throw.onnx');

describe.skipIf(!HAVE_POLICIES)('learned policies in the full scene', () => {
  it.each(['3', '531'])('sustain %s for 20 s without a drop', async (pattern) => {
    const loaded = await loadPolicyFolder('policies');
    if (!loaded.ok) throw new Error(loaded.message);
    const r = await judgeJuggle({
      patterns: [pattern],
      eachS: 20,
      totalS: 20,
      options: { handPeriodS: 0.5, dwellRatio: 0.7, windMps2: 0 },
      policies: loaded.policies,
      controller: 'learned',
      nowMs: () => performance.now(),
    });
    expect(r.reasons.at(-1)).toMatch(/^sustained/);
    expect(r.drops).toBe(0);
    expect(r.throws).toBeGreaterThanOrEqual(77);
  });
});
