// JugglerDef: every physical parameter of the simulated juggler, with units and sources.
// `defaultJugglerDef()` is a 1.75 m, 75 kg adult; docs/physics.md explains each source.

/** Joint order inside every per-joint array: shoulder, elbow, wrist. */
export const JOINT_NAMES = ['shoulder', 'elbow', 'wrist'] as const;
export const JOINT_COUNT = 3;

// Anthropometry after Winter, "Biomechanics and Motor Control of Human Movement" (4th ed., 2009),
// Table 4.1 (Dempster's segment data) and Fig. 4.1 (segment lengths as fractions of height H).
export const BODY_HEIGHT_M = 1.75;
export const BODY_MASS_KG = 75;
const UPPER_ARM_LENGTH_M = 0.186 * BODY_HEIGHT_M; // 0.326 m
const FOREARM_LENGTH_M = 0.146 * BODY_HEIGHT_M; // 0.256 m
const HAND_LENGTH_M = 0.108 * BODY_HEIGHT_M; // 0.189 m
const UPPER_ARM_MASS_KG = 0.028 * BODY_MASS_KG; // 2.1 kg
const FOREARM_MASS_KG = 0.016 * BODY_MASS_KG; // 1.2 kg
const HAND_MASS_KG = 0.006 * BODY_MASS_KG; // 0.45 kg

// Peak isometric joint torques of healthy adult men (planar projection, one value per joint):
// shoulder abduction/flexion ~60-90 N·m and elbow flexion/extension ~45-75 N·m (Harbo, Brincks &
// Andersen 2012, Eur J Appl Physiol 112:267-275); wrist radial deviation ~11 N·m (Delp, Grierson &
// Buchanan 1996, J Biomech 29:1371-1375). docs/physics.md records how these were chosen.
export const MAX_SHOULDER_TORQUE_NM = 90;
export const MAX_ELBOW_TORQUE_NM = 70;
export const MAX_WRIST_TORQUE_NM = 11;

/** One rigid arm segment; its local axis points from the proximal joint to the distal one. */
export interface SegmentDef {
  name: string;
  lengthM: number;
  massKg: number;
  /** Centre of mass distance from the proximal joint, as a fraction of the length. */
  comFraction: number;
  /** Radius of gyration about the centre of mass, as a fraction of the length. */
  gyrationFraction: number;
}

/** One revolute joint, in the ANATOMICAL convention shared by both arms (see `JugglerDef`). */
export interface JointDef {
  name: (typeof JOINT_NAMES)[number];
  lowerRad: number;
  upperRad: number;
  maxTorqueNm: number;
  /** Cap on the servo's commanded joint speed, rad/s (human joints rarely exceed it). */
  maxSpeedRadPerS: number;
}

/** A point in one arm's frame: shoulder-relative metres, x medial (toward the body midline), y up. */
export interface ArmPoint {
  x: number;
  y: number;
}

/**
 * The juggler. World frame: metres, y up, floor at y = 0, origin below the torso centre, +x is
 * the juggler's LEFT (see src/sim/snapshot.ts). The right arm hangs from x = -shoulderHalfWidthM.
 *
 * Joint angles are ANATOMICAL and identical for both arms: every angle is measured from the
 * previous segment (the shoulder from straight down), positive = medial rotation (toward the
 * body midline). For the right arm that is counter-clockwise in the world frame; the left arm
 * is its mirror image, so its planck joint angle is the negative of the anatomical one.
 */
export interface JugglerDef {
  /** Control step of every actuation and observation, seconds (thesis Table 1: 10 ms). */
  controlDtS: number;
  /** planck sub-steps per control step; the servo law is re-evaluated at each one. */
  substeps: number;
  velocityIterations: number;
  positionIterations: number;
  gravityMps2: number;
  shoulderHeightM: number;
  /** Distance from the midline to each shoulder joint centre, metres. */
  shoulderHalfWidthM: number;
  /** Segments from the shoulder outward: upper arm, forearm, hand. */
  segments: [SegmentDef, SegmentDef, SegmentDef];
  joints: [JointDef, JointDef, JointDef];
  /** Distance from the wrist to the palm point that catches and holds the ball, metres. */
  palmOffsetM: number;
  /**
   * Servo rate kp/kv, 1/s: each sub-step the joint motor's target speed is
   * `rate·(θ̄ − θ)`, its torque capped at the joint limit (the thesis's kp 1200, kv 70 → 17.1).
   */
  servoRatePerS: number;
  /**
   * Targets may lie this far beyond each joint limit (rad): the servo's speed is rate·(θ̄ − θ),
   * so a target capped AT the limit would starve a fast swing that ends near it; the joint's
   * own limit still stops the joint.
   */
  targetMarginRad: number;
  ballRadiusM: number;
  ballMassKg: number;
  /** A free ball whose centre passes within this distance of an empty catching palm is caught. */
  catchRadiusM: number;
  /** Nominal catch point ("catching line" height) in the arm frame, used by director and envs. */
  catchPoint: ArmPoint;
  /** Nominal release point in the arm frame. */
  throwPoint: ArmPoint;
  /** A free ball outside |x| <= boundsHalfWidthM or above boundsTopM is a drop. */
  boundsHalfWidthM: number;
  boundsTopM: number;
  /** Torso drawing: half width and height span (metres) and head radius. */
  torsoHalfWidthM: number;
  torsoBottomM: number;
  headRadiusM: number;
}

/** The default juggler: a 1.75 m, 75 kg adult with human torque limits and a 67 mm, 120 g ball. */
export function defaultJugglerDef(): JugglerDef {
  return {
    controlDtS: 0.01,
    substeps: 2,
    velocityIterations: 8,
    positionIterations: 3,
    gravityMps2: 9.81,
    shoulderHeightM: 0.818 * BODY_HEIGHT_M, // 1.43 m (Winter Fig. 4.1)
    shoulderHalfWidthM: 0.19,
    segments: [
      {
        name: 'upper arm',
        lengthM: UPPER_ARM_LENGTH_M,
        massKg: UPPER_ARM_MASS_KG,
        comFraction: 0.436,
        gyrationFraction: 0.322,
      },
      {
        name: 'forearm',
        lengthM: FOREARM_LENGTH_M,
        massKg: FOREARM_MASS_KG,
        comFraction: 0.43,
        gyrationFraction: 0.303,
      },
      {
        name: 'hand',
        lengthM: HAND_LENGTH_M,
        massKg: HAND_MASS_KG,
        comFraction: 0.506,
        gyrationFraction: 0.297,
      },
    ],
    joints: [
      // Shoulder: -2.6 rad raises the arm laterally to ~150°; +0.9 rad swings it across the front.
      {
        name: 'shoulder',
        lowerRad: -2.6,
        upperRad: 0.9,
        maxTorqueNm: MAX_SHOULDER_TORQUE_NM,
        maxSpeedRadPerS: 25,
      },
      // Elbow: no hyperextension; ~150° flexion.
      {
        name: 'elbow',
        lowerRad: 0,
        upperRad: 2.6,
        maxTorqueNm: MAX_ELBOW_TORQUE_NM,
        maxSpeedRadPerS: 35,
      },
      // Wrist: frontal-plane projection of flexion and radial/ulnar deviation.
      {
        name: 'wrist',
        lowerRad: -1.2,
        upperRad: 1.2,
        maxTorqueNm: MAX_WRIST_TORQUE_NM,
        maxSpeedRadPerS: 40,
      },
    ],
    palmOffsetM: 0.08,
    servoRatePerS: 1200 / 70,
    targetMarginRad: 1.0,
    ballRadiusM: 0.0335,
    ballMassKg: 0.12,
    catchRadiusM: 0.07,
    catchPoint: { x: -0.06, y: -0.38 },
    throwPoint: { x: 0.1, y: -0.38 },
    boundsHalfWidthM: 4,
    boundsTopM: 40,
    torsoHalfWidthM: 0.17,
    torsoBottomM: 0.85,
    headRadiusM: 0.11,
  };
}

/** Clear messages for a def that cannot be simulated; empty when the def is usable. */
export function validateJugglerDef(def: JugglerDef): string[] {
  const problems: string[] = [];
  const positive = (what: string, v: number) => {
    if (!(Number.isFinite(v) && v > 0))
      problems.push(`${what} must be a positive number, got ${v}`);
  };
  positive('controlDtS', def.controlDtS);
  if (!Number.isInteger(def.substeps) || def.substeps < 1)
    problems.push(`substeps must be an integer >= 1, got ${def.substeps}`);
  positive('gravityMps2', def.gravityMps2);
  positive('servoRatePerS', def.servoRatePerS);
  if (!(def.targetMarginRad >= 0))
    problems.push(`targetMarginRad must be >= 0, got ${def.targetMarginRad}`);
  positive('ballRadiusM', def.ballRadiusM);
  positive('ballMassKg', def.ballMassKg);
  positive('catchRadiusM', def.catchRadiusM);
  def.segments.forEach((s, i) => {
    positive(`segments[${i}].lengthM`, s.lengthM);
    positive(`segments[${i}].massKg`, s.massKg);
  });
  def.joints.forEach((j, i) => {
    if (!(j.lowerRad < j.upperRad))
      problems.push(`joints[${i}] (${j.name}): lowerRad must be below upperRad`);
    positive(`joints[${i}].maxTorqueNm`, j.maxTorqueNm);
    positive(`joints[${i}].maxSpeedRadPerS`, j.maxSpeedRadPerS);
  });
  return problems;
}
