// Fixed-timestep accumulator: turns wall-clock frame time into a whole number of 10 ms simulation
// steps, so physics never sees a frame delta. Pure; the animation loop (jugglerRunner.ts) drives
// it.

/** The simulation's control step, seconds (thesis Table 1). */
export const SIM_STEP_S = 0.01;
/** A frame longer than this (tab in background, breakpoint) is not caught up; seconds. */
export const MAX_FRAME_S = 0.1;
/** Most steps run in one frame, so a slow machine slows the juggler down instead of freezing. */
export const MAX_STEPS_PER_FRAME = 20;

export class StepClock {
  /** Simulated seconds owed but not yet stepped, always in [0, SIM_STEP_S) after `advance`. */
  private owedS = 0;

  /** Steps to run for a frame of `frameS` wall seconds at `speed` × real time. */
  advance(frameS: number, speed: number): number {
    if (!Number.isFinite(frameS) || frameS <= 0 || !(speed > 0)) return 0;
    this.owedS += Math.min(frameS, MAX_FRAME_S) * speed;
    // The epsilon keeps 0.03 s at 1× from giving 2 steps through rounding (0.03 / 0.01 = 2.9999…).
    let steps = Math.floor(this.owedS / SIM_STEP_S + 1e-9);
    if (steps > MAX_STEPS_PER_FRAME) {
      steps = MAX_STEPS_PER_FRAME;
      this.owedS = 0;
    } else {
      this.owedS = Math.max(0, this.owedS - steps * SIM_STEP_S);
    }
    return steps;
  }

  reset(): void {
    this.owedS = 0;
  }
}
