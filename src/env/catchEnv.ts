// CatchEnv: the right arm of the juggler must catch one incoming ball (thesis §3.3.1, §4.1).
// Same world code as the juggle (src/sim), with one arm and one ball; obs via observations.ts.
/*
 * ## Description
 * A ball thrown by either hand (values 1-11, hand period 0.4-0.6 s, dwell ~0.7, with noise and
 * wind) comes down toward the right hand, which has just thrown. The hand is in catch mode: the
 * ball is caught automatically when its centre passes within `catchRadiusM` (7 cm) of the palm.
 *
 * ## Observation (15 floats, arm frame: shoulder-relative, x medial, y up; SI units; clipped)
 * | i     | name                  | unit  | bounds        |
 * |-------|-----------------------|-------|---------------|
 * | 0-1   | hand_x, hand_y        | m     | ±0.7          |
 * | 2-3   | hand_vx, hand_vy      | m/s   | ±15           |
 * | 4-5   | ball_x, ball_y        | m     | ±3, [-1.5,12] |
 * | 6-7   | ball_vx, ball_vy      | m/s   | ±20           |
 * | 8-10  | q_shoulder/elbow/wrist| rad   | joint limits  |
 * | 11-13 | w_shoulder/elbow/wrist| rad/s | ±60           |
 * | 14    | wind_x                | m/s²  | ±3            |
 * The thesis's state (§4.1.1) plus joint speeds (the arm's state is then Markov) and the wind.
 *
 * ## Action (3 floats in [-1, 1])
 * Target joint angles, -1 = lower limit, +1 = upper limit (src/env/actions.ts, the one mapping);
 * held for the 10 ms step by the joint servos.
 *
 * ## Reward (thesis eq. 3.2-3.4, Table 1 weights; src/env/rewards.ts)
 * every step: −w1·Σ_j|ω_t − ω_{t−1}| (− w_intercept·|palm − intercept|, off by default);
 * at the end: +w2·R_catch, R_catch = −1 on a miss, −min(1, |p̄_y − p_y|) on a catch (p̄_y: the
 * catching line, the def's catch point height; p_y: the palm height at the catch); on a catch
 * also −w_height·|p̄_y − p_y| and −w_handover·d/(1 + d) (both off by default; see rewards.ts).
 *
 * ## Termination vs truncation
 * terminated: the ball is caught, or it is out of reach (below the arm's reach and falling,
 * off to the side, or dropped), or the physics faulted (NaN / blow-up; counts as a miss).
 * truncated: `maxSteps` steps (default 150 = 1.5 s) without either.
 *
 * ## Versions
 * catch-v1: first version (this file).
 * catch-v2: an episode truncated at `maxSteps` without a catch pays the miss (−w2), as a ball
 *   that left the arm's reach does; new weight `height` (−w·|p̄_y − p_y| on a catch, default 0).
 *   Unknown config keys and non-numeric weights are refused.
 * catch-v3: new weight `handover` (−w·d/(1 + d) on a catch, d the arm's distance from the throw
 *   env's start distribution: src/env/handover.ts; default 0) and info `handoverDistance`,
 *   `handoverCost` (d / (1 + d)).
 *   Later, same episodes and default reward: task field `ownThrowWindMps2` (0 by default: no
 *   draw): the hand's own throw before the episode aims into a wind within that range, so the
 *   palm starts with the sideways velocity a throw into the wind leaves it.
 */
import type { JugglerDef } from '../sim/def';
import { defaultJugglerDef } from '../sim/def';
import { mulberry32 } from '../sim/random';
import { createWorld, type JugglerWorld } from '../sim/world';
import { applyAction, ACTION_SIZE } from './actions';
import { medialSign } from './frames';
import { descendingCrossing } from './intercept';
import { buildCatchObservation, CATCH_OBS_SIZE } from './observations';
import { defaultCatchRewardWeights, effortCost, type CatchRewardWeights } from './rewards';
import { envConfigProblems } from './configCheck';
import { handoverCost, handoverDistance, handoverStateOfObservation } from './handover';
import {
  resolveTaskDistribution,
  sampleCatchTask,
  validateTaskDistribution,
  type CatchTask,
  type TaskDistribution,
} from './tasks';
import type { Env, EnvResetOptions, EnvStepResult } from './types';

export const CATCH_ENV_VERSION = 'catch-v3';

/** A ball this far below the shoulder (m) is out of the arm's reach (palm reach is 0.66 m). */
const OUT_OF_REACH_BELOW_M = -0.75;
/** A ball this far from the shoulder sideways (m), falling and below the shoulder, is lost. */
const OUT_OF_REACH_SIDE_M = 1.2;

export interface CatchEnvConfig {
  def?: JugglerDef;
  task?: Partial<TaskDistribution>;
  rewards?: Partial<CatchRewardWeights>;
  maxSteps?: number;
  /** Seed used when reset() is called without one the first time. */
  seed?: number;
}

export class CatchEnv implements Env {
  readonly name = 'catch';
  readonly obsSize = CATCH_OBS_SIZE;
  readonly actionSize = ACTION_SIZE;
  readonly def: JugglerDef;
  readonly task: TaskDistribution;
  readonly weights: CatchRewardWeights;
  readonly maxSteps: number;
  /** The env's world (right arm only); exposed for tests and tools. */
  readonly world: JugglerWorld;
  private rng: () => number;
  private ball = 0;
  private steps = 0;
  private done = true;
  private current: CatchTask | null = null;
  private readonly prevSpeeds = new Float64Array(3);
  private readonly speeds = new Float64Array(3);
  private readonly tmp = new Float64Array(4);
  private readonly cross = new Float64Array(4);

  constructor(config: CatchEnvConfig = {}) {
    this.def = config.def ?? defaultJugglerDef();
    const problems = envConfigProblems(config, defaultCatchRewardWeights());
    if (
      config.maxSteps !== undefined &&
      !(Number.isInteger(config.maxSteps) && config.maxSteps > 0)
    )
      problems.push(`maxSteps must be a positive integer, got ${JSON.stringify(config.maxSteps)}`);
    this.task = resolveTaskDistribution(config.task);
    if (problems.length === 0) problems.push(...validateTaskDistribution(this.task));
    if (problems.length > 0) throw new Error(`invalid catch env config: ${problems.join('; ')}`);
    this.weights = { ...defaultCatchRewardWeights(), ...config.rewards };
    this.maxSteps = config.maxSteps ?? 150;
    this.rng = mulberry32(config.seed ?? 0);
    this.world = createWorld(this.def, { arms: 'right' });
  }

  /** The task of the current episode (for evaluation and tests). */
  get episode(): CatchTask | null {
    return this.current;
  }

  /** The ball id of the current episode. */
  get ballId(): number {
    return this.ball;
  }

  reset(options: EnvResetOptions = {}): {
    obs: Float32Array;
    info: Record<string, number | boolean | string>;
  } {
    if (options.seed !== undefined) this.rng = mulberry32(options.seed);
    const task = sampleCatchTask(this.rng, this.def, this.task);
    this.current = task;
    const w = this.world;
    w.reset(task.arm.anglesRad);
    w.setArmState(0, task.arm.anglesRad, task.arm.speedsRadPerS);
    w.setWind(task.windMps2);
    this.ball = w.addBallInFlight(task.ball.x, task.ball.y, task.ball.vx, task.ball.vy);
    w.setCatchMode(0, true);
    w.getJointSpeeds(0, this.prevSpeeds);
    this.steps = 0;
    this.done = false;
    const obs = new Float32Array(this.obsSize);
    buildCatchObservation(w, 0, this.ball, obs);
    return {
      obs,
      info: {
        value: task.rhythm.value,
        fromArm: task.fromArm,
        handPeriodS: task.rhythm.handPeriodS,
        windMps2: task.windMps2,
        timeToCatchS: task.timeToCatchS,
      },
    };
  }

  step(action: Float32Array): EnvStepResult {
    if (this.done) throw new Error('CatchEnv.step() called after the episode ended; call reset()');
    const w = this.world;
    const def = this.def;
    applyAction(w, 0, action);
    w.step();
    this.steps++;
    w.getJointSpeeds(0, this.speeds);
    const effort = effortCost(this.prevSpeeds, this.speeds);
    let reward = -this.weights.effort * effort;
    this.prevSpeeds.set(this.speeds);

    // effort: this step's Σ|Δω| (rad/s) before weighting, for logging the reward balance.
    const info: Record<string, number | boolean | string> = {
      caught: false,
      missed: false,
      effort,
    };
    let terminated = false;
    for (const e of w.drainEvents()) {
      if (e.kind === 'catch' && e.ball === this.ball) {
        const palmY = e.y - w.getShoulder(0).y;
        const err = Math.abs(def.catchPoint.y - palmY);
        reward += this.weights.catch * -Math.min(1, err) - this.weights.height * err;
        info.caught = true;
        info.catchHeightErrorM = err;
        terminated = true;
      } else if (e.kind === 'nan') {
        info.fault = e.message;
        terminated = true;
      }
    }
    if (!terminated) {
      w.getBallState(this.ball, this.tmp);
      const sh = w.getShoulder(0);
      const bx = medialSign(0) * (this.tmp[0] - sh.x);
      const by = this.tmp[1] - sh.y;
      const falling = this.tmp[3] < 0;
      const lost =
        w.getBallStatus(this.ball) !== 0 ||
        (falling && by < OUT_OF_REACH_BELOW_M) ||
        (falling && by < 0 && Math.abs(bx) > OUT_OF_REACH_SIDE_M);
      if (lost) terminated = true;
      else if (this.weights.intercept !== 0)
        reward -= this.weights.intercept * this.interceptDistance();
    }
    const truncated = !terminated && this.steps >= this.maxSteps;
    // A ball still uncaught at the time limit is a miss too (catch-v2).
    if ((terminated || truncated) && info.caught !== true) {
      reward -= this.weights.catch;
      info.missed = true;
    }
    this.done = terminated || truncated;
    info.steps = this.steps;
    const obs = new Float32Array(this.obsSize);
    buildCatchObservation(w, 0, this.ball, obs);
    if (info.caught === true) {
      // The throw policy starts from this very state (its observation has the same head).
      const d = handoverDistance(handoverStateOfObservation(obs), this.task);
      const cost = handoverCost(d);
      reward -= this.weights.handover * cost;
      info.handoverDistance = d;
      info.handoverCost = cost;
    }
    return { obs, reward, terminated, truncated, info };
  }

  /** Distance (m) from the palm to where the ball will cross the catching line (0 if none). */
  private interceptDistance(): number {
    const w = this.world;
    const sh = w.getShoulder(0);
    w.getBallState(this.ball, this.tmp);
    const ok = descendingCrossing(
      this.tmp[0] - sh.x,
      this.tmp[1] - sh.y,
      this.tmp[2],
      this.tmp[3],
      w.wind,
      this.def.gravityMps2,
      this.def.catchPoint.y,
      this.cross,
    );
    if (!ok) return 0;
    w.getHandPosition(0, this.tmp);
    return Math.hypot(
      this.tmp[0] - sh.x - this.cross[0],
      this.tmp[1] - sh.y - this.def.catchPoint.y,
    );
  }
}
