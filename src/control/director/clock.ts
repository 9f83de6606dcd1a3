// The director's beat clock: absolute beat numbers <-> simulated time, for both hands.
// One beat is half a hand period (async: hands alternate beats; sync: both hands on even beats).

export interface BeatClock {
  /** Seconds between consecutive beats (= hand period / 2). */
  readonly beatS: number;
  /** Simulated time of beat 0, in seconds (the lead-in before the first throw). */
  readonly beatZeroS: number;
  /** Time of an absolute beat, in seconds. */
  timeOfBeat(beat: number): number;
  /** The last beat at or before time `timeS` (may be negative during the lead-in). */
  beatAtOrBefore(timeS: number): number;
}

/** A clock with beats every `handPeriodS / 2` seconds, beat 0 at `beatZeroS`. */
export function createBeatClock(handPeriodS: number, beatZeroS: number): BeatClock {
  if (!(handPeriodS > 0) || !Number.isFinite(handPeriodS))
    throw new RangeError(`hand period must be a positive number of seconds, got ${handPeriodS}`);
  const beatS = handPeriodS / 2;
  return {
    beatS,
    beatZeroS,
    timeOfBeat: (beat) => beatZeroS + beat * beatS,
    // A small epsilon so that a time computed as timeOfBeat(b) maps back to b despite rounding.
    beatAtOrBefore: (timeS) => Math.floor((timeS - beatZeroS) / beatS + 1e-9),
  };
}

/**
 * Control steps from `nowS` until the step on which something due at `timeS` happens: the step
 * nearest it, the earlier one on a tie (a beat half-way between two steps). 0 means this step.
 * The one rule for both when the director releases a ball and the time left its throw policy is
 * told, so that the two agree to the step, as they do in the throw env.
 */
export function stepsUntil(timeS: number, nowS: number, dtS: number): number {
  return Math.max(0, Math.ceil((timeS - nowS) / dtS - 0.5 - 1e-6));
}
