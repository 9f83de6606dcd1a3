// Reward terms of the thesis (eq. 3.2-3.8) with Table 1 weights as defaults.
// Effort is per step; the catch and release terms are paid once, at the terminal step.

/** Catch reward R = w1·R_effort + w2·R_catch (+ optional intercept shaping, off by default). */
export interface CatchRewardWeights {
  /** w1: weight of R_effort = −Σ_j |ω_t − ω_{t−1}| (rad/s), every step. Thesis: 0.12. */
  effort: number;
  /** w2: weight of R_catch = −1 on a miss, −|p̄_y − p_y| (m, capped at 1) on a catch. Thesis: 1.0. */
  catch: number;
  /**
   * Stabilising shaping after the thesis's 3D catch: −w·|palm − intercept| (m) every step, where
   * the intercept is where the ball's path crosses the catching line. Thesis 2D: 0 (off).
   */
  intercept: number;
  /**
   * Extra weight on the catch height: −w·|p̄_y − p_y| (m) on a catch, so that a clean catch at
   * the catching line scores clearly above a sloppy one (R_catch alone separates 2 cm from 0 cm
   * by 0.02 against 1 for a miss). Thesis: 0 (off).
   */
  height: number;
  /**
   * Weight of the handover cost on a catch: −w·d/(1 + d), d how far the arm's state at the catch
   * lies outside the throw env's start distribution (hand angle, palm velocity, wrist spin:
   * src/env/handover.ts). The throw policy takes the arm where the catch leaves it. Thesis: 0 (off).
   */
  handover: number;
}

/** Throw reward R = w3·R_effort + w4·R_position + w5·R_velocity. */
export interface ThrowRewardWeights {
  /** w3: weight of R_effort, every step. Thesis: 0.29. */
  effort: number;
  /** w4: weight of −‖p̄ − p‖² (m²) at release. Thesis: 9.0. */
  position: number;
  /** w5: weight of −‖v̄ − v‖² ((m/s)²) at release. Thesis: 1.4. */
  velocity: number;
  /**
   * Weight of −ln(1 + e / RELATIVE_ERROR_SCALE) at release, e the relative release-velocity error
   * ‖v̄ − v‖ / ‖v̄‖: steep near e = 0, so the last percent of precision still pays, and bounded
   * for wild throws. Thesis: 0 (off).
   */
  logVelocity: number;
  /**
   * Weight of −ln(1 + d / POSITION_ERROR_SCALE_M) at release, d = ‖p̄ − p‖ (m): the release point
   * on the same bounded, steep-near-zero scale as logVelocity (the quadratic position term is
   * either negligible near the point or, weighted up, swamps the velocity term far from it).
   * Thesis: 0 (off).
   */
  logPosition: number;
  /**
   * Weight of −ln(1 + a / RELATIVE_ERROR_SCALE) at release, a the AIMED relative error
   * ‖v_aim − v‖ / ‖v̄‖ with v_aim = v̄ + (p̄ − p) / T the velocity that still lands the ball on the
   * catch point at the catch time from where it was actually released (T the air time). The
   * release point is then free: a ball released 5 cm off and aimed from there lands as well as one
   * released on p̄. `a · ‖v̄‖ · T` is the landing miss at the catch time. Thesis: 0 (off).
   */
  logAimedVelocity: number;
  /**
   * Weight of −ln(1 + m / LANDING_MISS_SCALE_M) at release, m = ‖v_aim − v‖ · T (m) the distance
   * by which the ball misses the catch point at the catch time (v_aim as for logAimedVelocity).
   * The same relative error misses by far more on a high throw (‖v̄‖ · T is 2 m for a 3, 30 m for
   * a 7 at a 0.9 s hand period), so this asks the high throws for the precision the catch needs.
   * Thesis: 0 (off).
   */
  logLandingMiss: number;
}

/** e at which the log-velocity term has fallen to −ln 2 (2 % relative error). */
export const RELATIVE_ERROR_SCALE = 0.02;

/** Release position error (m) at which the log-position term has fallen to −ln 2. */
export const POSITION_ERROR_SCALE_M = 0.02;

/** Landing miss (m) at which the log-landing-miss term has fallen to −ln 2. */
export const LANDING_MISS_SCALE_M = 0.05;

export function defaultCatchRewardWeights(): CatchRewardWeights {
  return { effort: 0.12, catch: 1.0, intercept: 0, height: 0, handover: 0 };
}

export function defaultThrowRewardWeights(): ThrowRewardWeights {
  return {
    effort: 0.29,
    position: 9.0,
    velocity: 1.4,
    logVelocity: 0,
    logPosition: 0,
    logAimedVelocity: 0,
    logLandingMiss: 0,
  };
}

/** Σ_j |ω_t − ω_{t−1}| over the arm's joints (rad/s): the thesis's jerk penalty before weighting. */
export function effortCost(previousSpeeds: ArrayLike<number>, speeds: ArrayLike<number>): number {
  let sum = 0;
  for (let k = 0; k < speeds.length; k++) sum += Math.abs(speeds[k] - previousSpeeds[k]);
  return sum;
}

/** −ln(1 + e / RELATIVE_ERROR_SCALE) for a relative release-velocity error e (before weighting). */
export function logVelocityTerm(relativeError: number): number {
  return -Math.log1p(relativeError / RELATIVE_ERROR_SCALE);
}

/** −ln(1 + d / POSITION_ERROR_SCALE_M) for a release position error d in metres (before weighting). */
export function logPositionTerm(errorM: number): number {
  return -Math.log1p(errorM / POSITION_ERROR_SCALE_M);
}

/** −ln(1 + m / LANDING_MISS_SCALE_M) for a landing miss m in metres (before weighting). */
export function logLandingMissTerm(missM: number): number {
  return -Math.log1p(missM / LANDING_MISS_SCALE_M);
}

/**
 * Problems with a partial reward-weight object from a config (unknown keys, non-finite numbers),
 * each naming the key; empty when usable. A misspelled weight must not be silently ignored.
 */
export function rewardWeightProblems(given: unknown, defaults: object, where: string): string[] {
  if (given === undefined) return [];
  if (typeof given !== 'object' || given === null || Array.isArray(given))
    return [`${where} must be an object of reward weights`];
  const known = Object.keys(defaults);
  const out: string[] = [];
  for (const [key, value] of Object.entries(given)) {
    if (!known.includes(key))
      out.push(`${where}.${key} is not a reward weight (known: ${known.join(', ')})`);
    else if (typeof value !== 'number' || !Number.isFinite(value))
      out.push(`${where}.${key} must be a finite number, got ${JSON.stringify(value)}`);
  }
  return out;
}
