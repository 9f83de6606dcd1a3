// The ONE place where normalised actions in [-1, 1] become joint targets (and back).
// Action k is joint k's anatomical target: -1 = its lower limit − def.targetMarginRad,
// +1 = its upper limit + def.targetMarginRad (the joint's own limit still stops it).
import { JOINT_COUNT, type JugglerDef } from '../sim/def';
import type { JugglerWorld } from '../sim/world';
import type { Hand } from '../siteswap/types';
import type { SpaceSpec } from './types';

export const ACTION_SIZE = JOINT_COUNT;

/** Action names and bounds for the env spec. */
export function actionSpace(): SpaceSpec {
  return {
    names: ['target_shoulder', 'target_elbow', 'target_wrist'],
    low: [-1, -1, -1],
    high: [1, 1, 1],
  };
}

/** Maps an action (clipped to [-1, 1]; NaN counts as 0) to anatomical joint targets, rad. */
export function actionToTargets(
  def: JugglerDef,
  action: ArrayLike<number>,
  out: Float64Array,
): void {
  for (let k = 0; k < JOINT_COUNT; k++) {
    const j = def.joints[k];
    let a = action[k];
    if (!(a >= -1)) a = a > 1 ? 1 : a === undefined || Number.isNaN(a) ? 0 : -1;
    else if (a > 1) a = 1;
    const lo = j.lowerRad - def.targetMarginRad;
    const hi = j.upperRad + def.targetMarginRad;
    out[k] = 0.5 * (lo + hi) + 0.5 * a * (hi - lo);
  }
}

/** Inverse of actionToTargets: the action whose targets are `targetsRad` (clipped to [-1, 1]). */
export function targetsToAction(
  def: JugglerDef,
  targetsRad: ArrayLike<number>,
  out: Float32Array | Float64Array,
): void {
  for (let k = 0; k < JOINT_COUNT; k++) {
    const j = def.joints[k];
    const lo = j.lowerRad - def.targetMarginRad;
    const hi = j.upperRad + def.targetMarginRad;
    const a = (2 * targetsRad[k] - (lo + hi)) / (hi - lo);
    out[k] = Math.max(-1, Math.min(1, a));
  }
}

const scratchTargets = new Float64Array(JOINT_COUNT);

/**
 * Applies a normalised action to an arm of the world (either arm: angles are anatomical, so
 * the mirrored left arm takes the same action as the right). Reads action[offset..offset+2].
 */
export function applyAction(
  world: JugglerWorld,
  arm: Hand,
  action: ArrayLike<number>,
  offset = 0,
): void {
  if (offset === 0) actionToTargets(world.def, action, scratchTargets);
  else
    actionToTargets(
      world.def,
      [action[offset], action[offset + 1], action[offset + 2]],
      scratchTargets,
    );
  world.setJointTargets(arm, scratchTargets);
}
