// The handover distance: how far a catch's end state lies outside the throw env's start box.
import { describe, expect, it } from 'vitest';
import {
  HANDOVER_FREE_WRIST_SPEED_RAD_PER_S,
  HANDOVER_SCALES,
  handoverCost,
  handoverDistance,
  handoverStateOfObservation,
} from '../../src/env/handover';
import { ThrowEnv } from '../../src/env';
import { defaultTaskDistribution, resolveTaskDistribution } from '../../src/env/tasks';
import { NEUTRAL_HAND_ANGLE_RAD } from '../../src/sim/pose';

const t = defaultTaskDistribution();
const inside = {
  palmVx: 0,
  palmVy: -1,
  handAngleRad: NEUTRAL_HAND_ANGLE_RAD,
  wristSpeedRadPerS: 0,
};

describe('handover distance', () => {
  it('is 0 inside the throw start box and grows by each scaled excess', () => {
    expect(handoverDistance(inside, t)).toBe(0);
    const turned = { ...inside, handAngleRad: NEUTRAL_HAND_ANGLE_RAD - 0.35 - 0.7 };
    expect(handoverDistance(turned, t)).toBeCloseTo(0.7 / HANDOVER_SCALES.handAngleRad, 12);
    expect(handoverDistance({ ...inside, palmVy: 0.8 + 1.5 }, t)).toBeCloseTo(1.5, 12);
    expect(handoverDistance({ ...inside, palmVx: -0.6 - 0.25 }, t)).toBeCloseTo(0.25, 12);
    const spin = { ...inside, wristSpeedRadPerS: -(HANDOVER_FREE_WRIST_SPEED_RAD_PER_S + 20) };
    expect(handoverDistance(spin, t)).toBeCloseTo(2, 12);
    const all = {
      palmVx: 1.6,
      palmVy: 1.8,
      handAngleRad: turned.handAngleRad,
      wristSpeedRadPerS: 22,
    };
    expect(handoverDistance(all, t)).toBeCloseTo(1 + 1 + 2 + 2, 12);
  });

  it('follows the task distribution it is given', () => {
    const wide = resolveTaskDistribution({
      throwStartVyMps: [-2.5, 4],
      throwStartWristSpeedRadPerS: 30,
    });
    expect(handoverDistance({ ...inside, palmVy: 3, wristSpeedRadPerS: 25 }, wide)).toBe(0);
    expect(handoverDistance({ ...inside, palmVy: 3, wristSpeedRadPerS: 25 }, t)).toBeGreaterThan(0);
  });

  it('costs d/(1 + d): 0 at 0, rising, below 1', () => {
    expect(handoverCost(0)).toBe(0);
    expect(handoverCost(1)).toBeCloseTo(0.5, 12);
    expect(handoverCost(1e6)).toBeLessThan(1);
    expect(handoverCost(2)).toBeGreaterThan(handoverCost(1));
  });

  it('puts the throw env’s own starts (nearly all) inside the box', () => {
    const env = new ThrowEnv({ seed: 3 });
    let outside = 0;
    for (let i = 0; i < 500; i++) {
      const d = handoverDistance(handoverStateOfObservation(env.reset().obs), env.task);
      if (d > 0.05) outside++;
    }
    // The clip to the joint limits can push a drawn start slightly out; no more than a few.
    expect(outside).toBeLessThan(10);
  });
});
