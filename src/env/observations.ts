// Observation builders shared by the envs and the director: identical vectors in training and in
// the two-arm juggle. All quantities in the ARM FRAME (src/env/frames.ts), SI units, clipped.
import { JOINT_COUNT, type JugglerDef } from '../sim/def';
import type { JugglerWorld } from '../sim/world';
import type { Hand } from '../siteswap/types';
import { medialSign } from './frames';
import type { SpaceSpec } from './types';

/** Shared head of both observations: hand, ball, joint angles and speeds. */
const COMMON: [string, number, number][] = [
  ['hand_x', -0.7, 0.7],
  ['hand_y', -0.7, 0.7],
  ['hand_vx', -15, 15],
  ['hand_vy', -15, 15],
  ['ball_x', -3, 3],
  ['ball_y', -1.5, 12],
  ['ball_vx', -20, 20],
  ['ball_vy', -20, 20],
];
const JOINT_SPEED_BOUND_RAD_PER_S = 60;

function buildSpace(def: JugglerDef, tail: [string, number, number][]): SpaceSpec {
  const rows: [string, number, number][] = [...COMMON];
  def.joints.forEach((j) => rows.push([`q_${j.name}`, j.lowerRad, j.upperRad]));
  def.joints.forEach((j) =>
    rows.push([`w_${j.name}`, -JOINT_SPEED_BOUND_RAD_PER_S, JOINT_SPEED_BOUND_RAD_PER_S]),
  );
  rows.push(...tail);
  return { names: rows.map((r) => r[0]), low: rows.map((r) => r[1]), high: rows.map((r) => r[2]) };
}

/** Catch observation: COMMON, q (3), ω (3), wind_x (arm frame, m/s²). */
export function catchObservationSpace(def: JugglerDef): SpaceSpec {
  return buildSpace(def, [['wind_x', -3, 3]]);
}

/** Throw observation: COMMON, q (3), ω (3), time left (s), wanted release velocity (arm frame). */
export function throwObservationSpace(def: JugglerDef): SpaceSpec {
  return buildSpace(def, [
    ['time_left', 0, 0.6],
    ['want_vx', -8, 8],
    ['want_vy', -2, 16],
  ]);
}

export const CATCH_OBS_SIZE = 8 + 2 * JOINT_COUNT + 1;
export const THROW_OBS_SIZE = 8 + 2 * JOINT_COUNT + 3;

const scratch = new Float64Array(4);
const boundsCache = new WeakMap<JugglerDef, { catch: SpaceSpec; throw: SpaceSpec }>();

function boundsFor(def: JugglerDef): { catch: SpaceSpec; throw: SpaceSpec } {
  let b = boundsCache.get(def);
  if (!b) {
    b = { catch: catchObservationSpace(def), throw: throwObservationSpace(def) };
    boundsCache.set(def, b);
  }
  return b;
}

/** Writes the common head (hand, ball, q, ω) of an observation into out[0..13]. */
function writeCommon(world: JugglerWorld, arm: Hand, ballId: number, out: Float32Array): void {
  const s = medialSign(arm);
  const sh = world.getShoulder(arm);
  world.getHandPosition(arm, scratch);
  out[0] = s * (scratch[0] - sh.x);
  out[1] = scratch[1] - sh.y;
  world.getHandVelocity(arm, scratch);
  out[2] = s * scratch[0];
  out[3] = scratch[1];
  world.getBallState(ballId, scratch);
  out[4] = s * (scratch[0] - sh.x);
  out[5] = scratch[1] - sh.y;
  out[6] = s * scratch[2];
  out[7] = scratch[3];
  world.getJointAngles(arm, scratch);
  out[8] = scratch[0];
  out[9] = scratch[1];
  out[10] = scratch[2];
  world.getJointSpeeds(arm, scratch);
  out[11] = scratch[0];
  out[12] = scratch[1];
  out[13] = scratch[2];
}

function clip(out: Float32Array, space: SpaceSpec): void {
  for (let i = 0; i < space.low.length; i++) {
    const v = out[i];
    if (v < space.low[i]) out[i] = space.low[i];
    else if (v > space.high[i]) out[i] = space.high[i];
    else if (Number.isNaN(v)) out[i] = 0;
  }
}

/**
 * The catch observation of `arm` for ball `ballId` (see catchObservationSpace), written into
 * out[0..CATCH_OBS_SIZE-1]. Works for either arm of any world: the left arm is mirrored.
 */
export function buildCatchObservation(
  world: JugglerWorld,
  arm: Hand,
  ballId: number,
  out: Float32Array,
): void {
  writeCommon(world, arm, ballId, out);
  out[14] = medialSign(arm) * world.wind;
  clip(out, boundsFor(world.def).catch);
}

/**
 * The throw observation of `arm` holding ball `ballId`: `timeLeftS` until the automatic release
 * and the wanted release velocity [vx, vy] in the WORLD frame (m/s; mirrored here), written into
 * out[0..THROW_OBS_SIZE-1].
 */
export function buildThrowObservation(
  world: JugglerWorld,
  arm: Hand,
  ballId: number,
  timeLeftS: number,
  wantedVelocityMps: ArrayLike<number>,
  out: Float32Array,
): void {
  writeCommon(world, arm, ballId, out);
  out[14] = timeLeftS;
  out[15] = medialSign(arm) * wantedVelocityMps[0];
  out[16] = wantedVelocityMps[1];
  clip(out, boundsFor(world.def).throw);
}
