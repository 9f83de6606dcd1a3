// A sample of the session's model-based test (tests/control/sessionModel.ts) on the planck scene
// with the reference controller: real hands may drop a ball, after which only the safety checks
// hold (no exception, no fault, the director's books agree with the balls the world has on stage).
import { describe, it } from 'vitest';
import { createJugglerSession } from '../../src/control/index';
import { createReferencePolicies } from '../../src/control/reference';
import { BALL_AIRBORNE, BALL_HELD_LEFT, BALL_HELD_RIGHT } from '../../src/sim/snapshot';
import { checkSessionModel, type Stage } from './sessionModel';

function planckStage(pattern: string): Stage {
  const r = createJugglerSession({ pattern, policies: createReferencePolicies() });
  if (!r.ok) throw new Error(r.message);
  const session = r.session;
  const onStage = () => {
    const s = session.snapshot();
    let n = 0;
    for (let i = 0; i < s.ballCount; i++) {
      const st = s.ballState[i];
      if (st === BALL_AIRBORNE || st === BALL_HELD_RIGHT || st === BALL_HELD_LEFT) n++;
    }
    return n;
  };
  return { session, onStage };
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
