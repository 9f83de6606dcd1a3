// Throw timing from the thesis (eq. 2.1-2.3): flight time, dwell, vertical and horizontal
// release speed of a throw of a given value. A beat is half a hand period, in async and sync alike.

/** Gravity used by the thesis's eq. 2.2, m/s^2. */
export const GRAVITY_MPS2 = 9.81;
/** Hand period of the thesis's Table 1, s (its text gives 0.55 s for 3 balls down to 0.44 s for 7). */
export const DEFAULT_HAND_PERIOD_S = 0.5;
/** Fraction of a hand period a ball spends in the hand (thesis: about 70 %). */
export const DEFAULT_DWELL_RATIO = 0.7;
/** Dwell ratio for a throw of value 1, which must be thrown again on the next beat (thesis: 0.2). */
export const DEFAULT_DWELL_RATIO_VALUE_1 = 0.2;

export interface TimingOptions {
  /** Time between two throws of the same hand, s (two beats). */
  handPeriodS: number;
  /** Dwell time / hand period for values >= 2, in [0, 1). */
  dwellRatio: number;
  /** Dwell ratio used instead for value 1 (default 0.2, as in the thesis). */
  dwellRatioValue1?: number;
}

export interface ThrowTiming {
  /** Time the ball is in the air, s (eq. 2.1: P_hand (0.5 C - D_ratio)); 0 for value 0. */
  flightTimeS: number;
  /** Time the ball is held before this throw, s (P_hand x D_ratio); 0 for value 0. */
  dwellS: number;
  /** Vertical release speed for landing at release height, m/s (eq. 2.2: g T / 2). */
  verticalSpeedMps: number;
}

export function defaultTimingOptions(): Required<TimingOptions> {
  return {
    handPeriodS: DEFAULT_HAND_PERIOD_S,
    dwellRatio: DEFAULT_DWELL_RATIO,
    dwellRatioValue1: DEFAULT_DWELL_RATIO_VALUE_1,
  };
}

/** Seconds per beat: half a hand period. */
export function beatSeconds(handPeriodS: number): number {
  return handPeriodS / 2;
}

/**
 * Timing of a throw of `value` beats. Value 0 (empty hand) gives zeros. Value 2 follows the same
 * formula (a short hop); a director may choose to hold it instead. Options out of range are a
 * programming error and throw a RangeError, as does a value whose flight time would not be positive.
 */
export function throwTiming(value: number, options: TimingOptions): ThrowTiming {
  const { handPeriodS, dwellRatio } = options;
  const dwellRatioValue1 = options.dwellRatioValue1 ?? DEFAULT_DWELL_RATIO_VALUE_1;
  if (!(handPeriodS > 0) || !Number.isFinite(handPeriodS))
    throw new RangeError(`handPeriodS must be a positive number of seconds, got ${handPeriodS}`);
  for (const [name, r] of [
    ['dwellRatio', dwellRatio],
    ['dwellRatioValue1', dwellRatioValue1],
  ] as const) {
    if (!(r >= 0 && r < 1)) throw new RangeError(`${name} must be in [0, 1), got ${r}`);
  }
  if (!Number.isInteger(value) || value < 0)
    throw new RangeError(`throw value must be a whole number >= 0, got ${value}`);
  if (value === 0) return { flightTimeS: 0, dwellS: 0, verticalSpeedMps: 0 };
  const ratio = value === 1 ? dwellRatioValue1 : dwellRatio;
  const flightTimeS = handPeriodS * (0.5 * value - ratio);
  if (!(flightTimeS > 0))
    throw new RangeError(
      `a throw of ${value} with dwell ratio ${ratio} has no flight time (0.5 x ${value} - ${ratio} <= 0)`,
    );
  return {
    flightTimeS,
    dwellS: handPeriodS * ratio,
    verticalSpeedMps: (GRAVITY_MPS2 * flightTimeS) / 2,
  };
}

/** Horizontal release speed to cover `distanceM` between throw and catch in `flightTimeS` (eq. 2.3). */
export function horizontalSpeedMps(distanceM: number, flightTimeS: number): number {
  if (!(flightTimeS > 0)) throw new RangeError(`flightTimeS must be > 0, got ${flightTimeS}`);
  return distanceM / flightTimeS;
}

/** Peak height above the release point for a vertical release speed, m (v^2 / 2g). */
export function apexHeightM(verticalSpeedMps: number): number {
  return (verticalSpeedMps * verticalSpeedMps) / (2 * GRAVITY_MPS2);
}
