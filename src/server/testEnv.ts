// A tiny point-reaching env served as `test-reach`: lets the server, the trainer and the parity
// tests run end to end without the planck juggler. Not a juggling task; never shipped as a policy.
import type { Env, EnvResetOptions, EnvStepResult, SpaceSpec } from '../env/types';
import { mulberry32, signedUnit, type Rng } from '../sim/random';

/** Control step, seconds (the same 10 ms as the juggler). */
const REACH_DT_S = 0.01;
/** Largest hand speed an action of ±1 commands, m/s. */
const REACH_MAX_SPEED_MPS = 2;
/** The hand counts as on target within this distance, m. */
const REACH_SUCCESS_RADIUS_M = 0.05;
/** Episodes are cut (truncated) after this many steps. */
const REACH_MAX_STEPS = 60;
/** Hand and target live in the square [-REACH_HALF_WIDTH_M, REACH_HALF_WIDTH_M]². */
const REACH_HALF_WIDTH_M = 0.5;

export const TEST_REACH_OBSERVATION: SpaceSpec = {
  names: ['hand_x', 'hand_y', 'target_dx', 'target_dy'],
  low: [-0.5, -0.5, -1, -1],
  high: [0.5, 0.5, 1, 1],
};
export const TEST_REACH_ACTION: SpaceSpec = {
  names: ['hand_vx', 'hand_vy'],
  low: [-1, -1],
  high: [1, 1],
};

export class TestReachEnv implements Env {
  readonly name = 'test-reach';
  readonly obsSize = 4;
  readonly actionSize = 2;
  private random: Rng;
  private hand = [0, 0];
  private target = [0, 0];
  private steps = 0;

  constructor(seed = 0) {
    this.random = mulberry32(seed);
  }

  reset(options?: EnvResetOptions): { obs: Float32Array; info: Record<string, number> } {
    if (options?.seed !== undefined) this.random = mulberry32(options.seed);
    const w = REACH_HALF_WIDTH_M;
    this.hand = [signedUnit(this.random) * w, signedUnit(this.random) * w];
    this.target = [signedUnit(this.random) * w, signedUnit(this.random) * w];
    this.steps = 0;
    return { obs: this.observe(), info: {} };
  }

  step(action: Float32Array): EnvStepResult {
    const w = REACH_HALF_WIDTH_M;
    for (let k = 0; k < 2; k++) {
      const a = Math.max(-1, Math.min(1, action[k]));
      this.hand[k] = Math.max(-w, Math.min(w, this.hand[k] + a * REACH_MAX_SPEED_MPS * REACH_DT_S));
    }
    this.steps++;
    const distance = Math.hypot(this.target[0] - this.hand[0], this.target[1] - this.hand[1]);
    const success = distance < REACH_SUCCESS_RADIUS_M;
    const truncated = !success && this.steps >= REACH_MAX_STEPS;
    const info: Record<string, number | boolean> = {};
    if (success || truncated) {
      info.success = success;
      info.distanceM = distance;
    }
    return {
      obs: this.observe(),
      reward: success ? 1 - distance : -distance,
      terminated: success,
      truncated,
      info,
    };
  }

  private observe(): Float32Array {
    return Float32Array.of(
      this.hand[0],
      this.hand[1],
      this.target[0] - this.hand[0],
      this.target[1] - this.hand[1],
    );
  }
}
