// Drop diagnosis: given the throw a dropped ball last left the hand with, say what went wrong --
// too short, too long, too wide or too narrow, or a good throw the catching hand missed.
import type { Hand } from '../siteswap/types';
import { ballisticPositionM, descendingCrossingTimeS, GRAVITY_MPS2 } from './director/targets';

/** A flight-time error above this (s) blames the throw's height. */
export const DROP_TIME_TOLERANCE_S = 0.06;
/** A landing-point error above this (m, horizontal) blames the throw's direction. */
export const DROP_DISTANCE_TOLERANCE_M = 0.1;

/** What the director recorded about one release. */
export interface ThrowRecord {
  ball: number;
  beat: number;
  hand: Hand;
  value: number;
  dest: Hand;
  releaseTimeS: number;
  releaseM: [number, number];
  wantedMps: [number, number];
  achievedMps: [number, number];
  /** Nominal flight time for this value (thesis eq. 2.1), s. */
  plannedFlightS: number;
  /** Destination hand's nominal catch point, world frame, m. */
  catchPointM: [number, number];
  /** True for a ball fed in by the start-up or an added ball (nobody's throw). */
  fed: boolean;
}

export type DropCause =
  'too short' | 'too long' | 'too wide' | 'too narrow' | 'missed catch' | 'not thrown';

export interface DropDiagnosis {
  cause: DropCause;
  /** Predicted minus planned flight time to the catch height, s (null if it never got there). */
  flightErrorS: number | null;
  /** Predicted minus planned horizontal landing point, m (positive = towards +x). */
  landingErrorM: number | null;
  /** The value of the throw that dropped (null when the ball was fed in or never thrown). */
  throwValue: number | null;
  message: string;
}

const HAND_NAME = ['right', 'left'] as const;

export function handName(hand: Hand): string {
  return HAND_NAME[hand];
}

function fmt(x: number, digits = 2): string {
  return x.toFixed(digits);
}

/**
 * Diagnoses a drop of ball `ball` at `dropTimeS` from its last release (undefined if it was never
 * released). Wind (m/s², +x) is taken into account when predicting where the throw would land.
 */
export function diagnoseDrop(
  ball: number,
  dropTimeS: number,
  last: ThrowRecord | undefined,
  windMps2: number,
  gravityMps2 = GRAVITY_MPS2,
): DropDiagnosis {
  const at = `at ${fmt(dropTimeS)} s: ball ${ball}`;
  if (!last)
    return {
      cause: 'not thrown',
      flightErrorS: null,
      landingErrorM: null,
      throwValue: null,
      message: `${at} fell before any throw (it left a hand without being released by the director)`,
    };
  const throwValue = last.fed ? null : last.value;
  const what = last.fed
    ? `fed in to the ${handName(last.dest)} hand for beat ${last.beat + last.value}`
    : `the ${last.value} thrown by the ${handName(last.hand)} hand at beat ${last.beat} (${fmt(last.releaseTimeS)} s) to the ${handName(last.dest)} hand`;
  const tCross = descendingCrossingTimeS(
    last.releaseM[1],
    last.achievedMps[1],
    last.catchPointM[1],
    gravityMps2,
  );
  const velocities = last.fed
    ? ''
    : ` (wanted ${fmt(last.wantedMps[0])}, ${fmt(last.wantedMps[1])} m/s; got ${fmt(last.achievedMps[0])}, ${fmt(last.achievedMps[1])} m/s)`;
  if (tCross === null)
    return {
      cause: 'too short',
      flightErrorS: null,
      landingErrorM: null,
      throwValue,
      message: `${at}, ${what}: too short, it never rose to the catch height${velocities}`,
    };
  const [xCross] = ballisticPositionM(
    last.releaseM,
    last.achievedMps,
    tCross,
    windMps2,
    gravityMps2,
  );
  const dt = tCross - last.plannedFlightS;
  const dx = xCross - last.catchPointM[0];
  // Outward = away from the body's midline (x = 0) at the catch point.
  const outward = Math.sign(last.catchPointM[0] || 1) * dx;
  let cause: DropCause;
  if (dt < -DROP_TIME_TOLERANCE_S) cause = 'too short';
  else if (dt > DROP_TIME_TOLERANCE_S) cause = 'too long';
  else if (Math.abs(dx) > DROP_DISTANCE_TOLERANCE_M)
    cause = outward > 0 ? 'too wide' : 'too narrow';
  else cause = 'missed catch';
  // Without the wind, would the same throw have landed within reach? Then the wind carried it.
  const [xCalm] = ballisticPositionM(last.releaseM, last.achievedMps, tCross, 0, gravityMps2);
  const byWind =
    windMps2 !== 0 &&
    Math.abs(dx) > DROP_DISTANCE_TOLERANCE_M &&
    Math.abs(xCalm - last.catchPointM[0]) <= DROP_DISTANCE_TOLERANCE_M;
  const error = `it would reach the catch height ${fmt(Math.abs(dt))} s ${dt < 0 ? 'early' : 'late'} and ${fmt(Math.abs(dx))} m ${outward > 0 ? 'outside' : 'inside'} the catch point${byWind ? `, carried there by the wind (${fmt(windMps2)} m/s²)` : ''}`;
  const message =
    cause === 'missed catch'
      ? `${at}, ${what}: missed catch, the throw was on target (${error}) but the ${handName(last.dest)} hand did not catch it`
      : `${at}, ${what}: ${cause}, ${error}${velocities}`;
  return { cause, flightErrorS: dt, landingErrorM: dx, throwValue, message };
}
