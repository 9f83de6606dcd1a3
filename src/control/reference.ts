// The scripted reference controller: analytic planar IK plus a catch → scoop → throw plan,
// behind the Policy interface and acting ONLY on env observations (a drop-in for the learned ones).
/*
 * Catch: predict where the ball crosses the catching line (gravity + the observed wind), put the
 * palm there by IK, and wait; if the ball is already below the line, chase where it will be.
 * Throw: at the release point solve IK, map the wanted velocity to joint speeds q̇_r (damped
 * pseudo-inverse, the weak wrist weighted down), and run a constant-acceleration stroke in joint
 * space ending at (q_r, q̇_r) when the time left reaches 0; before the stroke, wait at its start
 * (the scoop: the hand dips after the catch and swings up through the release point). During
 * the stroke a cubic re-planned each step from the observed joint state is blended in (below).
 * Targets lead the servo: the wanted joint speed over the next step is the plan's own speed plus
 * a position loop, v = (q_des(t+dt) − q_des(t))/dt + k·(q_des(t) − q), and the target that makes
 * the servo (speed = rate·(θ̄ − q), rate = kp/kv) run at v is θ̄ = q + v / rate.
 */
import { defaultJugglerDef, JOINT_COUNT, type JugglerDef } from '../sim/def';
import {
  armLengths,
  jointSpeedsForPalmVelocity,
  solvePalmIk,
  type ArmLengths,
} from '../sim/kinematics';
import { NEUTRAL_HAND_ANGLE_RAD } from '../sim/pose';
import { targetsToAction, ACTION_SIZE } from '../env/actions';
import { descendingCrossing } from '../env/intercept';
import { CATCH_OBS_SIZE, THROW_OBS_SIZE } from '../env/observations';
import type { Policy, PolicyRole } from './policy';

/** Tunable parameters of the scripted controller. */
export interface ReferenceParams {
  /** Position-loop rate k, 1/s (the error shrinks by k·dt per step; stable below 1/dt). */
  trackingRatePerS: number;
  /** Longest throw stroke, s. */
  maxStrokeS: number;
  /** Shortest throw stroke, s. */
  minStrokeS: number;
  /** Margin kept from each joint limit at the stroke start, rad. */
  strokeLimitMarginRad: number;
  /** Relative cost of moving each joint in the velocity pseudo-inverse. */
  jointWeights: [number, number, number];
  /** Share of a joint's speed cap a throw may plan to use before the others take over. */
  speedUseFraction: number;
  /** Palm workspace box for catch targets (arm frame, m). */
  catchBox: { xMin: number; xMax: number; yMin: number; yMax: number };
  /** When the ball is below the catching line, aim where it will be this far ahead, s. */
  chaseAheadS: number;
  /** On the release step, command the joint speeds that give v̄ exactly (see finalStepAction). */
  finalVelocityTargeting: boolean;
  /** Fraction of the sub-step speed decay that the release step compensates (measured best). */
  finalDecayCompensation: number;
  /**
   * Weight of the re-planned stroke (0 = the fixed plan only). Once the stroke has begun, each
   * step also plans a cubic from the observed joint state (q, q̇) to the release state (q_r, q̇_r)
   * over the time left, and the commanded speed blends the two: a late catch, or an arm off its
   * plan, is steered onto the release state instead of chasing a plan that began before it.
   */
  strokeReplanWeight: number;
  /** The re-planned cubic ends this many control steps after the time left runs out. */
  strokeReplanLeadSteps: number;
}

export function defaultReferenceParams(): ReferenceParams {
  return {
    trackingRatePerS: 45,
    maxStrokeS: 0.22,
    minStrokeS: 0.06,
    strokeLimitMarginRad: 0.05,
    jointWeights: [1, 1, 1],
    speedUseFraction: 0.95,
    catchBox: { xMin: -0.4, xMax: 0.4, yMin: -0.62, yMax: -0.05 },
    chaseAheadS: 0.03,
    finalVelocityTargeting: true,
    finalDecayCompensation: 0.7,
    // Tuned on seed 555 (1500 episodes): mean relative velocity error 0.0268 -> 0.0211.
    strokeReplanWeight: 0.7,
    strokeReplanLeadSteps: 0.15,
  };
}

/** Hand angles tried, in order, for a palm target whose first IK violates a joint limit. */
const HAND_ANGLE_CANDIDATES = [0, -0.3, 0.3, -0.6, 0.6, -0.9, 0.9, 1.2];

/** The controller's maths, one observation at a time (synchronous; no allocation per call). */
export class ReferenceController {
  readonly def: JugglerDef;
  readonly params: ReferenceParams;
  private readonly len: ArmLengths;
  private readonly rate: number;
  private readonly q = new Float64Array(3);
  private readonly qRel = new Float64Array(3);
  private readonly qdRel = new Float64Array(3);
  /** Plan position now and the plan's mean speed over the coming step. */
  private readonly qDes = new Float64Array(3);
  private readonly qdDes = new Float64Array(3);
  private readonly targets = new Float64Array(3);
  private readonly cross = new Float64Array(4);
  private readonly weights = new Float64Array(3);

  constructor(def: JugglerDef = defaultJugglerDef(), params: Partial<ReferenceParams> = {}) {
    this.def = def;
    this.params = { ...defaultReferenceParams(), ...params };
    this.len = armLengths(def);
    this.rate = def.servoRatePerS;
  }

  /**
   * Joint speeds for palm velocity (vx, vy) at pose q: the weighted damped pseudo-inverse, with
   * any joint asked for more than `speedUseFraction` of its speed cap made costlier (weight ×
   * (asked/allowed)²) and the solve repeated, so a saturated elbow hands work to the wrist and
   * shoulder instead of being asked for a speed the servo cannot give.
   */
  private solveJointSpeeds(q: Float64Array, vx: number, vy: number, out: Float64Array): void {
    const w = this.weights;
    for (let k = 0; k < JOINT_COUNT; k++) w[k] = this.params.jointWeights[k];
    for (let pass = 0; pass < 4; pass++) {
      jointSpeedsForPalmVelocity(this.len, q, vx, vy, w, 0.02, out);
      let changed = false;
      for (let k = 0; k < JOINT_COUNT; k++) {
        const allowed = this.params.speedUseFraction * this.def.joints[k].maxSpeedRadPerS;
        const ratio = Math.abs(out[k]) / allowed;
        if (ratio > 1.001) {
          w[k] *= ratio * ratio;
          changed = true;
        }
      }
      if (!changed) return;
    }
  }

  /** IK for a palm point trying hand angles until every joint is inside its limits. */
  private solveWithinLimits(x: number, y: number, out: Float64Array): void {
    let bestExcess = Infinity;
    for (const dh of HAND_ANGLE_CANDIDATES) {
      solvePalmIk(this.len, x, y, NEUTRAL_HAND_ANGLE_RAD + dh, this.q);
      let excess = 0;
      for (let k = 0; k < JOINT_COUNT; k++) {
        const j = this.def.joints[k];
        excess += Math.max(0, j.lowerRad - this.q[k], this.q[k] - j.upperRad);
      }
      if (excess < bestExcess) {
        bestExcess = excess;
        out.set(this.q);
      }
      if (excess === 0) return;
    }
  }

  /** Writes the action for a catch observation obs[off..] into out[outOff..]. */
  catchAction(obs: ArrayLike<number>, off: number, out: Float32Array, outOff: number): void {
    const p = this.params;
    const g = this.def.gravityMps2;
    const lineY = this.def.catchPoint.y;
    const bx = obs[off + 4];
    const by = obs[off + 5];
    const bvx = obs[off + 6];
    const bvy = obs[off + 7];
    const wind = obs[off + 14];
    let tx: number;
    let ty: number;
    if (descendingCrossing(bx, by, bvx, bvy, wind, g, lineY, this.cross)) {
      tx = this.cross[0];
      ty = lineY;
    } else {
      const t = p.chaseAheadS;
      tx = bx + bvx * t + 0.5 * wind * t * t;
      ty = by + bvy * t - 0.5 * g * t * t;
    }
    tx = Math.min(p.catchBox.xMax, Math.max(p.catchBox.xMin, tx));
    ty = Math.min(p.catchBox.yMax, Math.max(p.catchBox.yMin, ty));
    this.solveWithinLimits(tx, ty, this.qDes);
    this.qdDes.fill(0);
    this.writeAction(obs, off, out, outOff);
  }

  /** Duration of the throw stroke for wanted joint speeds qd at release pose q, s. */
  private strokeDuration(qRel: Float64Array, qdRel: Float64Array): number {
    const p = this.params;
    let t = p.maxStrokeS;
    for (let k = 0; k < JOINT_COUNT; k++) {
      const j = this.def.joints[k];
      // Stroke start q_r − q̇_r·T/2 must stay inside the limits (with a margin).
      const room = qdRel[k] > 0 ? qRel[k] - j.lowerRad : j.upperRad - qRel[k];
      const speed = Math.abs(qdRel[k]);
      if (speed > 1e-6) t = Math.min(t, (2 * Math.max(0, room - p.strokeLimitMarginRad)) / speed);
    }
    return Math.max(p.minStrokeS, t);
  }

  /** Writes the action for a throw observation obs[off..] into out[outOff..]. */
  throwAction(obs: ArrayLike<number>, off: number, out: Float32Array, outOff: number): void {
    const dt = this.def.controlDtS;
    // Releases happen between control steps, so the time left that matters is a whole number of
    // steps. A caller whose beat falls between steps releases at the step nearest it (after the
    // step where time left <= 1.5·dt): count the steps that way; env values (multiples of dt)
    // are unchanged.
    const timeLeft = Math.max(0, Math.ceil(obs[off + 14] / dt - 0.5 - 1e-4)) * dt;
    const wvx = obs[off + 15];
    const wvy = obs[off + 16];
    this.solveWithinLimits(this.def.throwPoint.x, this.def.throwPoint.y, this.qRel);
    this.solveJointSpeeds(this.qRel, wvx, wvy, this.qdRel);
    const T = this.strokeDuration(this.qRel, this.qdRel);
    // The servo holds each step's commanded speed, so the plan runs half a step ahead: the LAST
    // step's mean speed is then q̇_r (not q̇_r minus half a step of acceleration), and the start
    // is moved back by q̇_r·dt/2 so the palm still passes the release point at release.
    const s0 = Math.max(0, T - Math.max(0, timeLeft) + 0.5 * dt);
    const s1 = Math.max(0, T - Math.max(0, timeLeft - dt) + 0.5 * dt);
    for (let k = 0; k < JOINT_COUNT; k++) {
      const acc = this.qdRel[k] / T;
      const start = this.qRel[k] - 0.5 * this.qdRel[k] * T - 0.5 * this.qdRel[k] * dt;
      this.qDes[k] = start + 0.5 * acc * s0 * s0;
      this.qdDes[k] = (0.5 * acc * (s1 * s1 - s0 * s0)) / dt;
    }
    if (this.params.strokeReplanWeight > 0 && timeLeft < T)
      this.blendReplannedStroke(obs, off, timeLeft);
    if (timeLeft <= dt * 1.5 && this.params.finalVelocityTargeting) {
      this.finalStepAction(obs, off, wvx, wvy, out, outOff);
      return;
    }
    this.writeAction(obs, off, out, outOff);
  }

  /**
   * Blends qDes/qdDes with a cubic from the observed (q, q̇) to (q_r, q̇_r) over the time left
   * (+ strokeReplanLeadSteps·dt): its mean speed over the next step, and its start, which is q.
   */
  private blendReplannedStroke(obs: ArrayLike<number>, off: number, timeLeft: number): void {
    const dt = this.def.controlDtS;
    const w = this.params.strokeReplanWeight;
    const tau = timeLeft + this.params.strokeReplanLeadSteps * dt;
    const t1 = Math.min(dt, tau);
    for (let k = 0; k < JOINT_COUNT; k++) {
      const q = obs[off + 8 + k];
      const v = obs[off + 11 + k];
      const vr = this.qdRel[k];
      const dq = this.qRel[k] - q;
      // q(t) = q + v·t + c2·t² + c3·t³ with q(τ) = q_r, q̇(τ) = q̇_r.
      const c2 = (3 * dq - (2 * v + vr) * tau) / (tau * tau);
      const c3 = (-2 * dq + (v + vr) * tau) / (tau * tau * tau);
      const meanSpeed = v + c2 * t1 + c3 * t1 * t1;
      this.qdDes[k] = (1 - w) * this.qdDes[k] + w * meanSpeed;
      this.qDes[k] = (1 - w) * this.qDes[k] + w * q;
    }
  }

  /**
   * The release step: aim the joint speeds straight at v̄. The palm leaves with J(q_end)·q̇_end,
   * so solve q̇* = J⁺(q_end)·v̄ with q_end = q + (q̇ + q̇*)·dt/2 (two fixed-point passes) and pick the target whose servo
   * speed, decaying over the sub-steps as the joint moves, ends at q̇* (v_n = v_1(1 − rate·h)^(n−1)).
   */
  private finalStepAction(
    obs: ArrayLike<number>,
    off: number,
    wvx: number,
    wvy: number,
    out: Float32Array,
    outOff: number,
  ): void {
    const dt = this.def.controlDtS;
    for (let k = 0; k < JOINT_COUNT; k++) this.qdDes[k] = obs[off + 11 + k];
    for (let pass = 0; pass < 2; pass++) {
      // End pose: joints that must still speed up (torque-limited) ramp through the step, so
      // predict with the mean of the current and the commanded speed.
      for (let k = 0; k < JOINT_COUNT; k++)
        this.q[k] = obs[off + 8 + k] + 0.5 * (obs[off + 11 + k] + this.qdDes[k]) * dt;
      this.solveJointSpeeds(this.q, wvx, wvy, this.qdDes);
    }
    const h = dt / this.def.substeps;
    const decay = Math.pow(
      Math.max(0.2, 1 - this.rate * h),
      (this.def.substeps - 1) * this.params.finalDecayCompensation,
    );
    for (let k = 0; k < JOINT_COUNT; k++)
      this.targets[k] = obs[off + 8 + k] + this.qdDes[k] / decay / this.rate;
    targetsToAction(this.def, this.targets, this.q);
    for (let k = 0; k < ACTION_SIZE; k++) out[outOff + k] = this.q[k];
  }

  private writeAction(
    obs: ArrayLike<number>,
    off: number,
    out: Float32Array,
    outOff: number,
  ): void {
    const k = this.params.trackingRatePerS;
    // With sub-steps the servo's speed decays as q moves within the step; undo the mean loss.
    const subH = this.def.controlDtS / this.def.substeps;
    const boost = 1 / Math.max(0.5, 1 - 0.5 * this.rate * subH * (this.def.substeps - 1));
    for (let j = 0; j < JOINT_COUNT; j++) {
      const q = obs[off + 8 + j];
      const v = this.qdDes[j] + k * (this.qDes[j] - q);
      this.targets[j] = q + (boost * v) / this.rate;
    }
    targetsToAction(this.def, this.targets, this.q);
    for (let k = 0; k < ACTION_SIZE; k++) out[outOff + k] = this.q[k];
  }
}

/** The reference controller as a Policy for one role. */
export class ReferencePolicy implements Policy {
  readonly name: string;
  readonly obsSize: number;
  readonly actionSize = ACTION_SIZE;
  readonly controller: ReferenceController;

  constructor(
    readonly role: PolicyRole,
    def: JugglerDef = defaultJugglerDef(),
    params: Partial<ReferenceParams> = {},
  ) {
    this.name = `reference:${role}`;
    this.obsSize = role === 'catch' ? CATCH_OBS_SIZE : THROW_OBS_SIZE;
    this.controller = new ReferenceController(def, params);
  }

  /** Synchronous batch query (the Policy's act() wraps it). */
  actSync(
    obs: Float32Array,
    batch: number,
    out = new Float32Array(batch * ACTION_SIZE),
  ): Float32Array {
    if (obs.length < batch * this.obsSize)
      throw new Error(
        `${this.name}: expected ${batch}×${this.obsSize} observations, got ${obs.length} values`,
      );
    for (let i = 0; i < batch; i++) {
      if (this.role === 'catch')
        this.controller.catchAction(obs, i * this.obsSize, out, i * ACTION_SIZE);
      else this.controller.throwAction(obs, i * this.obsSize, out, i * ACTION_SIZE);
    }
    return out;
  }

  act(obs: Float32Array, batch: number): Promise<Float32Array> {
    return Promise.resolve(this.actSync(obs, batch));
  }
}

/** Both reference policies for a def. */
export function createReferencePolicies(def: JugglerDef = defaultJugglerDef()): {
  catch: ReferencePolicy;
  throw: ReferencePolicy;
} {
  return { catch: new ReferencePolicy('catch', def), throw: new ReferencePolicy('throw', def) };
}
