// The handover from catch to throw: how far the arm's state at a catch lies outside the throw
// env's start distribution (the post-catch states the throw policy learned from). In the juggler
// the throw policy takes the arm exactly where the catch left it, so a catch that ends the
// stroke turned, spinning or still moving hands the throw a start it never trained on.
import { NEUTRAL_HAND_ANGLE_RAD } from '../sim/pose';
import type { TaskDistribution } from './tasks';

/**
 * Wrist speed (rad/s) that costs nothing on top of the distribution's own wrist spread: the
 * throw env's starts get their joint speeds from the palm velocity, which spins the wrist by up
 * to about 1.4 rad/s (measured on 3000 default resets: 1st-99th percentile −1.35…+0.38).
 */
export const HANDOVER_FREE_WRIST_SPEED_RAD_PER_S = 2;

/** How much each excess counts in the handover distance: 1 unit per this much beyond the box. */
export const HANDOVER_SCALES = {
  /** rad of hand angle beyond throwStartHandAngleRad (the default box is ±0.35). */
  handAngleRad: 0.35,
  /** m/s of palm velocity (either axis) beyond throwStartVxMps / throwStartVyMps. */
  palmSpeedMps: 1,
  /** rad/s of wrist speed beyond the free speed. */
  wristSpeedRadPerS: 10,
} as const;

/** The arm at the handover, in the arm frame (the fields of the common observation head). */
export interface HandoverState {
  palmVx: number;
  palmVy: number;
  /** Hand angle, the sum of the three joint angles (rad). */
  handAngleRad: number;
  wristSpeedRadPerS: number;
}

/** How far x lies outside [lo, hi] (0 inside). */
function excess(x: number, lo: number, hi: number): number {
  return x < lo ? lo - x : x > hi ? x - hi : 0;
}

/**
 * The handover distance of `s` from the throw starts of `t`: the sum of its scaled excesses
 * (0 inside the box). Unbounded; `handoverCost` bounds it.
 */
export function handoverDistance(s: HandoverState, t: TaskDistribution): number {
  const angle = s.handAngleRad - NEUTRAL_HAND_ANGLE_RAD;
  const [a0, a1] = t.throwStartHandAngleRad;
  const wristFree = t.throwStartWristSpeedRadPerS + HANDOVER_FREE_WRIST_SPEED_RAD_PER_S;
  return (
    excess(angle, a0, a1) / HANDOVER_SCALES.handAngleRad +
    excess(s.palmVx, t.throwStartVxMps[0], t.throwStartVxMps[1]) / HANDOVER_SCALES.palmSpeedMps +
    excess(s.palmVy, t.throwStartVyMps[0], t.throwStartVyMps[1]) / HANDOVER_SCALES.palmSpeedMps +
    excess(Math.abs(s.wristSpeedRadPerS), 0, wristFree) / HANDOVER_SCALES.wristSpeedRadPerS
  );
}

/**
 * The handover cost d / (1 + d) of a distance d, in [0, 1): it keeps a slope everywhere, and a
 * catch however badly handed over still scores above a miss as long as its weight is below the
 * miss's.
 */
export function handoverCost(distance: number): number {
  return distance / (1 + distance);
}

/** The handover state in a catch or throw observation (the common head: see observations.ts). */
export function handoverStateOfObservation(obs: ArrayLike<number>): HandoverState {
  return {
    palmVx: obs[2],
    palmVy: obs[3],
    handAngleRad: obs[8] + obs[9] + obs[10],
    wristSpeedRadPerS: obs[13],
  };
}
