// The reinforcement-learning reward terms (catch height and handover, throw log-velocity), the miss paid on a
// truncated catch episode (catch-v2), and env configs that name unknown keys or non-numbers.
import { describe, expect, it } from 'vitest';
import { CatchEnv, ThrowEnv, createEnv } from '../../src/env';
import {
  logPositionTerm,
  logVelocityTerm,
  POSITION_ERROR_SCALE_M,
  RELATIVE_ERROR_SCALE,
} from '../../src/env/rewards';
import { ReferencePolicy } from '../../src/control/reference';

/** Runs one episode with the reference controller; returns the summed reward and the last info. */
function episode(env: CatchEnv | ThrowEnv, seed: number, act = true) {
  const ref = new ReferencePolicy(env.name as 'catch' | 'throw');
  let { obs } = env.reset({ seed });
  let total = 0;
  for (let t = 0; t < 1000; t++) {
    const a = act ? ref.actSync(obs, 1) : new Float32Array(3);
    const r = env.step(a);
    total += r.reward;
    obs = r.obs;
    if (r.terminated || r.truncated) return { total, info: r.info, truncated: r.truncated };
  }
  throw new Error('episode did not end');
}

describe('reward config', () => {
  it('refuses unknown keys and non-numbers, naming them', () => {
    expect(() => new CatchEnv({ rewards: { efort: 0 } as never })).toThrow(
      /rewards\.efort is not a reward weight \(known: effort, catch, intercept, height, handover\)/,
    );
    expect(() => new ThrowEnv({ rewards: { velocity: 'x' } as never })).toThrow(
      /rewards\.velocity must be a finite number, got "x"/,
    );
    expect(() => createEnv('catch', { reward: {} } as never)).toThrow(
      /"reward" is not an env config key/,
    );
    expect(() => createEnv('throw', { task: { handPeriod: [0.3, 1] } } as never)).toThrow(
      /task\.handPeriod is not a task distribution field/,
    );
    expect(() => new CatchEnv({ maxSteps: 0 })).toThrow(/maxSteps must be a positive integer/);
  });

  it('height adds −w·|p̄_y − p_y| to a catch', () => {
    for (const seed of [1, 2, 3, 4, 5]) {
      const plain = episode(new CatchEnv({ rewards: { effort: 0 } }), seed);
      const high = episode(new CatchEnv({ rewards: { effort: 0, height: 10 } }), seed);
      if (plain.info.caught !== true) continue;
      const err = Number(plain.info.catchHeightErrorM);
      expect(high.total).toBeCloseTo(plain.total - 10 * err, 5);
      return;
    }
    throw new Error('no catch in five reference episodes');
  });

  it('handover adds −w·d/(1 + d) to a catch, d its distance from the throw starts', () => {
    let positive = 0;
    for (const seed of [1, 2, 3, 4, 5, 6, 7, 8]) {
      const plain = episode(new CatchEnv({ rewards: { effort: 0 } }), seed);
      const handed = episode(new CatchEnv({ rewards: { effort: 0, handover: 0.5 } }), seed);
      if (plain.info.caught !== true) continue;
      const d = Number(plain.info.handoverDistance);
      expect(d).toBeGreaterThanOrEqual(0);
      if (d > 0) positive++;
      expect(handed.total).toBeCloseTo(plain.total - (0.5 * d) / (1 + d), 5);
      expect(Number(plain.info.handoverCost)).toBeCloseTo(d / (1 + d), 12);
    }
    // The reference catch ends some strokes outside the box: the term is not always zero.
    expect(positive).toBeGreaterThan(0);
  });

  it('a catch episode truncated at the time limit pays the miss', () => {
    // A ball thrown high (value 11) is still in the air after 5 steps.
    const env = new CatchEnv({ rewards: { effort: 0 }, maxSteps: 5, task: { values: [11] } });
    const r = episode(env, 7);
    expect(r.truncated).toBe(true);
    expect(r.info.missed).toBe(true);
    expect(r.total).toBeCloseTo(-1, 6);
  });

  it('logVelocity pays −w·ln(1 + e/0.02) at release', () => {
    expect(logVelocityTerm(0)).toBeCloseTo(0, 12);
    expect(logVelocityTerm(RELATIVE_ERROR_SCALE)).toBeCloseTo(-Math.log(2), 12);
    const only = { effort: 0, position: 0, velocity: 0, logVelocity: 2 };
    const r = episode(new ThrowEnv({ rewards: only }), 9);
    const e = Number(r.info.relativeVelocityError);
    expect(r.total).toBeCloseTo(2 * logVelocityTerm(e), 5);
  });

  it('logPosition pays −w·ln(1 + d/0.02 m) at release', () => {
    expect(logPositionTerm(POSITION_ERROR_SCALE_M)).toBeCloseTo(-Math.log(2), 12);
    const only = { effort: 0, position: 0, velocity: 0, logPosition: 3 };
    const r = episode(new ThrowEnv({ rewards: only }), 9);
    expect(r.total).toBeCloseTo(3 * logPositionTerm(Number(r.info.positionErrorM)), 5);
  });
});
