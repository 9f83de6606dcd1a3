// The measurement behind the actuation choice (docs/physics.md): the thesis's explicit torque PD
// (eq. 4.1, kp 1200, kv 70) applied with applyTorque versus the implicit motor servo, same arm.
// Prints one JSON line per run: `npx tsx scripts/actuation-study.ts`.
import { RevoluteJoint, Vec2, World, type Body } from 'planck';
import { defaultJugglerDef, JOINT_COUNT, type JugglerDef } from '../src/sim/def';
import { createWorld, segmentMassData } from '../src/sim/world';

interface ActuationResult {
  method: string;
  /** Physics step, s. */
  stepS: number;
  /** True when a joint went non-finite, above 1000 rad/s, or more than π from its target. */
  diverged: boolean;
  /** Largest |θ̄ − θ| over the last second of a 2 s hold-then-track run, rad (NaN if diverged). */
  maxTrackingErrorRad: number;
  /** Mean |θ̄ − θ| over the same second, rad. */
  meanTrackingErrorRad: number;
}

/** The joint targets of the study: a 1.5 Hz swing of all three joints around the ready pose. */
function targetAt(t: number, out: Float64Array): void {
  out[0] = -0.8 + 0.3 * Math.sin(2 * Math.PI * 1.5 * t);
  out[1] = 1.5 + 0.4 * Math.sin(2 * Math.PI * 1.5 * t + 1);
  out[2] = 0.3 + 0.3 * Math.sin(2 * Math.PI * 1.5 * t + 2);
}

/** A bare planck copy of the right arm (no motors) for explicit torques. */
function buildTorqueArm(def: JugglerDef): {
  world: World;
  bodies: Body[];
  joints: RevoluteJoint[];
} {
  const world = new World({ gravity: new Vec2(0, -def.gravityMps2), allowSleep: false });
  const torso = world.createBody({ type: 'static' });
  const x = -def.shoulderHalfWidthM;
  let y = def.shoulderHeightM;
  let parent = torso;
  const bodies: Body[] = [];
  const joints: RevoluteJoint[] = [];
  for (let k = 0; k < JOINT_COUNT; k++) {
    const seg = def.segments[k];
    const body = world.createBody({ type: 'dynamic', position: new Vec2(x, y), allowSleep: false });
    body.setMassData(segmentMassData(seg));
    const j = world.createJoint(new RevoluteJoint({}, parent, body, new Vec2(x, y)));
    if (!j) throw new Error('planck refused a joint');
    bodies.push(body);
    joints.push(j);
    parent = body;
    y -= seg.lengthM;
  }
  return { world, bodies, joints };
}

/** Runs the thesis's explicit PD at `stepS`, torques capped at the def's limits or not. */
function explicitPdRun(stepS: number, capTorque: boolean, kp = 1200, kv = 70): ActuationResult {
  const def = defaultJugglerDef();
  const { world, bodies, joints } = buildTorqueArm(def);
  const tgt = new Float64Array(3);
  const n = Math.round(2 / stepS);
  let maxErr = 0;
  let sumErr = 0;
  let count = 0;
  let diverged = false;
  for (let i = 0; i < n && !diverged; i++) {
    targetAt(i * stepS, tgt);
    for (let k = 0; k < JOINT_COUNT; k++) {
      const q = joints[k].getJointAngle();
      const w = joints[k].getJointSpeed();
      const lim = capTorque ? def.joints[k].maxTorqueNm : Infinity;
      const tau = Math.max(-lim, Math.min(lim, kp * (tgt[k] - q) - kv * w));
      // Joint torque: +τ on the child, −τ on the parent (the torso is static).
      bodies[k].applyTorque(tau, true);
      if (k > 0) bodies[k - 1].applyTorque(-tau, true);
    }
    world.step(stepS, 8, 3);
    for (let k = 0; k < JOINT_COUNT; k++) {
      const q = joints[k].getJointAngle();
      const w = joints[k].getJointSpeed();
      if (!Number.isFinite(q) || !Number.isFinite(w) || Math.abs(w) > 1000) diverged = true;
      if (Math.abs(tgt[k] - q) > Math.PI) diverged = true;
      if ((i + 1) * stepS > 1) {
        const e = Math.abs(tgt[k] - q);
        maxErr = Math.max(maxErr, e);
        sumErr += e;
        count++;
      }
    }
  }
  return {
    method: `explicit torque PD kp ${kp} kv ${kv} (applyTorque, ${capTorque ? 'capped' : 'uncapped'})`,
    stepS,
    diverged,
    maxTrackingErrorRad: diverged ? NaN : maxErr,
    meanTrackingErrorRad: diverged ? NaN : sumErr / Math.max(1, count),
  };
}

/** Runs the world's implicit servo (motorSpeed = (kp/kv)(θ̄ − θ), torque-capped) at 10 ms. */
function servoRun(def: JugglerDef = defaultJugglerDef()): ActuationResult {
  const w = createWorld(def, { arms: 'right' });
  const tgt = new Float64Array(3);
  const q = new Float64Array(3);
  targetAt(0, tgt);
  w.setArmState(0, tgt, [0, 0, 0]);
  const n = Math.round(2 / def.controlDtS);
  let maxErr = 0;
  let sumErr = 0;
  let count = 0;
  for (let i = 0; i < n; i++) {
    targetAt(i * def.controlDtS, tgt);
    w.setJointTargets(0, tgt);
    w.step();
    w.getJointAngles(0, q);
    if ((i + 1) * def.controlDtS > 1)
      for (let k = 0; k < JOINT_COUNT; k++) {
        const e = Math.abs(tgt[k] - q[k]);
        maxErr = Math.max(maxErr, e);
        sumErr += e;
        count++;
      }
  }
  return {
    method: `implicit motor servo rate ${def.servoRatePerS.toFixed(1)}/s, ${def.substeps} sub-steps`,
    stepS: def.controlDtS / def.substeps,
    diverged: w.faulted,
    maxTrackingErrorRad: maxErr,
    meanTrackingErrorRad: sumErr / Math.max(1, count),
  };
}

/** The comparison recorded in docs/physics.md. */
function compareActuation(): ActuationResult[] {
  return [
    explicitPdRun(0.01, false),
    explicitPdRun(0.001, false),
    explicitPdRun(0.01, true),
    explicitPdRun(0.001, true),
    explicitPdRun(0.0002, true),
    servoRun(),
  ];
}

for (const r of compareActuation()) console.log(JSON.stringify(r));
