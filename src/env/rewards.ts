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
}

/** Throw reward R = w3·R_effort + w4·R_position + w5·R_velocity. */
export interface ThrowRewardWeights {
  /** w3: weight of R_effort, every step. Thesis: 0.29. */
  effort: number;
  /** w4: weight of −‖p̄ − p‖² (m²) at release. Thesis: 9.0. */
  position: number;
  /** w5: weight of −‖v̄ − v‖² ((m/s)²) at release. Thesis: 1.4. */
  velocity: number;
}

export function defaultCatchRewardWeights(): CatchRewardWeights {
  return { effort: 0.12, catch: 1.0, intercept: 0 };
}

export function defaultThrowRewardWeights(): ThrowRewardWeights {
  return { effort: 0.29, position: 9.0, velocity: 1.4 };
}

/** Σ_j |ω_t − ω_{t−1}| over the arm's joints (rad/s): the thesis's jerk penalty before weighting. */
export function effortCost(previousSpeeds: ArrayLike<number>, speeds: ArrayLike<number>): number {
  let sum = 0;
  for (let k = 0; k < speeds.length; k++) sum += Math.abs(speeds[k] - previousSpeeds[k]);
  return sum;
}
