// A sample of the session's model-based test (tests/control/sessionModel.ts) on the planck scene:
// with the reference controller, and with the learned policies under the human noise, whose balls
// fall: after a drop only the safety checks hold (no exception, no fault, the director's books
// agree with the balls the world has on stage), and the juggle goes on (switches taken, 3 settles).
import { existsSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { loadPolicyFolder } from '../../src/cli/policyFolder';
import type { Policy } from '../../src/control/policy';
import { createJugglerSession } from '../../src/control/index';
import { createReferencePolicies } from '../../src/control/reference';
import { checkSessionModel, snapshotStage, type Stage } from './sessionModel';

const HAVE_POLICIES = existsSync('policies/catch.onnx') && existsSync('policies/throw.onnx');

function planckStage(
  pattern: string,
  policies: { catch: Policy; throw: Policy } = createReferencePolicies(),
  options = {},
): Stage {
  const r = createJugglerSession({ pattern, policies, options });
  if (!r.ok) throw new Error(r.message);
  return snapshotStage(r.session);
}

describe('the session as a model (planck, reference controller)', () => {
  it('holds the model over a sample of random action sequences (40; MODEL_PLANCK_RUNS)', async () => {
    await checkSessionModel((p) => planckStage(p), {
      runs: Number(process.env.MODEL_PLANCK_RUNS ?? 40),
      seed: Number(process.env.MODEL_SEED ?? 152027),
      settleSteps: 800,
      perfectHands: false,
    });
  }, 240_000);
});

describe.skipIf(!HAVE_POLICIES)('the session as a model (planck, learned, human noise)', () => {
  // Each run starts on 9, which drops within 3 s (its first drop at 2.4 s with seed 0).
  it('goes on after drops over a few short sequences from 9 (3; MODEL_LEARNED_RUNS)', async () => {
    const runs = Number(process.env.MODEL_LEARNED_RUNS ?? 3);
    const loaded = await loadPolicyFolder('policies');
    if (!loaded.ok) throw new Error(loaded.message);
    const { dropped } = await checkSessionModel(
      (p, v) => planckStage(p, loaded.policies, { noiseScale: 1, seed: v }),
      {
        runs,
        seed: Number(process.env.MODEL_SEED ?? 152027),
        settleSteps: 600,
        perfectHands: false,
        maxCommands: 10,
        start: { pattern: '9', steps: 300 },
      },
    );
    // Every run dropped (9 from the start): the runs did test the juggle after a drop.
    expect(dropped).toBe(runs);
  }, 240_000);
});
