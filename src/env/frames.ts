// The ARM FRAME of observations: shoulder-relative metres, x medial (toward the body midline),
// y up. The left arm's frame is the mirror image of the right's, so one policy serves both arms.
import type { JugglerWorld } from '../sim/world';
import type { Hand } from '../siteswap/types';

/** +1 for the right arm (medial = world +x), -1 for the left arm (medial = world -x). */
export function medialSign(arm: Hand): number {
  return arm === 0 ? 1 : -1;
}

/** World point → arm frame, into out[0..1]. */
export function worldPointToArm(
  world: JugglerWorld,
  arm: Hand,
  x: number,
  y: number,
  out: Float64Array | Float32Array,
): void {
  const s = world.getShoulder(arm);
  out[0] = medialSign(arm) * (x - s.x);
  out[1] = y - s.y;
}

/** Arm-frame point → world, into out[0..1]. */
export function armPointToWorld(
  world: JugglerWorld,
  arm: Hand,
  x: number,
  y: number,
  out: Float64Array | Float32Array,
): void {
  const s = world.getShoulder(arm);
  out[0] = s.x + medialSign(arm) * x;
  out[1] = s.y + y;
}

/** A world velocity or acceleration x-component in the arm frame (y is unchanged). */
export function worldXToArm(arm: Hand, vx: number): number {
  return medialSign(arm) * vx;
}
