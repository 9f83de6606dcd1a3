// Episode distributions of the catch and throw envs: what the director will ask of one arm.
// Incoming balls thrown by either hand (values 1-11, hand periods 0.4-0.6 s, dwell ~0.7, noise,
// wind); throws of values 1-11 to the same or the other hand from post-catch arm states.
import { airTimeS, ballisticVelocity } from '../sim/ballistics';
import type { ArmPoint, JugglerDef } from '../sim/def';
import { armLengths, jointSpeedsForPalmVelocity, solvePalmIk } from '../sim/kinematics';
import { NEUTRAL_HAND_ANGLE_RAD } from '../sim/pose';
import { uniform, type Rng } from '../sim/random';
import { cappedNormal, MAX_NOISE_SCALE, noisyReleaseVelocity } from '../sim/releaseNoise';
import type { Hand } from '../siteswap/types';

export interface TaskDistribution {
  /** Throw values to draw from (beats); a 1 is a quick hand-to-hand pass, a 2 a low same-hand toss. */
  values: number[];
  /** Relative weight of each entry of `values` (default: equal). */
  valueWeights?: number[];
  /** Hand period range, s (thesis text: 0.44-0.55 s for 7 down to 3 balls). */
  handPeriodS: [number, number];
  /** Dwell ratio range for values >= 2 (thesis: 0.7). */
  dwellRatio: [number, number];
  /** Dwell ratio range for a 1 (thesis: 0.2). */
  dwellRatioValue1: [number, number];
  /** Probability that an episode has wind, and its largest magnitude, m/s². */
  windProbability: number;
  maxWindMps2: number;
  /** Fraction of the wind's drift the thrower compensated (1 = aimed exactly at the catch point). */
  windCompensation: [number, number];
  /** Cap on the uncompensated wind drift at the catching line, m (beyond it no arm can reach). */
  maxWindDriftM: number;
  /** Catch env: uniform ± noise on where the incoming ball lands around the catch point, m. */
  landingNoiseM: number;
  /** Catch env: relative noise on the incoming ball's air time. */
  airTimeNoiseFraction: number;
  /** Catch env: how long before the nominal catch the episode starts, s (hand just threw). */
  leadTimeS: [number, number];
  /** Throw env: fraction of the nominal dwell time left at the start (a late catch leaves less). */
  dwellLeftFraction: [number, number];
  /** Uniform ± noise on the start hand position around its nominal point, m. */
  startPositionNoiseM: number;
  /**
   * Throw env: the palm starts this far (± m) either side of the catch point along the
   * catching line, where the reference catches end (measured 5-95%: −0.11…+0.10 m).
   */
  catchEndSpreadM: number;
  /**
   * Throw env: share of throws of value >= 3 made soon after catching a 1 (it arrives late in the
   * beat), with only `shortDwellS` left: in the juggler a 7 or 9 after a 1 has 0.12-0.20 s
   * (measured on 711 and 9111), below the ordinary dwell's range.
   */
  shortDwellFraction: number;
  /** Throw env: the time left of those throws, s. */
  shortDwellS: [number, number];
  /**
   * Throw env: probability that the wanted velocity aims into a wind (uniform within
   * ±maxWindMps2), as the director aims into the wind it feels; 0 (the default) leaves the
   * episodes exactly as before. Aimed into a 2 m/s² wind, a 7 wants 1.2 m/s more sideways.
   */
  throwWindProbability: number;
  /**
   * Throw env, the post-catch arm: the hand angle's offset from neutral (rad), the palm's height
   * about the catch point (m) and its velocity (arm frame, m/s). A catch may end the stroke
   * turned, higher or still moving up: a learned catch does not end where the reference's do.
   */
  throwStartHandAngleRad: [number, number];
  throwStartHeightM: [number, number];
  throwStartVxMps: [number, number];
  throwStartVyMps: [number, number];
  /** Throw env: ± spin of the wrist on top of the palm velocity, rad/s (0: none drawn). */
  throwStartWristSpeedRadPerS: number;
  /**
   * Throw env: share of episodes whose start is drawn from the throwStart* ranges above; the
   * others draw from the defaults' ranges (1, the default: all from the ranges above).
   */
  throwStartSpreadProbability: number;
  /**
   * Both envs: a rhythm is drawn again while its vertical release speed g·T/2 exceeds this,
   * m/s (0: no cap). A wide tempo range asks for throws beyond the body's reach otherwise.
   */
  maxThrowSpeedMps: number;
  /**
   * Catch env: the incoming ball leaves the thrower's hand with the juggler's execution noise at
   * this scale (speed and direction, src/sim/releaseNoise.ts; 1 = the human default), on top of
   * the landing and air-time noise above. 0, the default: none drawn (the episodes stay).
   * Release-time noise needs no draw here: it moves the whole flight, as `leadTimeS` does.
   */
  releaseNoiseScale: number;
  /**
   * Catch env: the hand's own throw just before the episode (whose release velocity the palm still
   * carries) aims into a wind drawn within ± this, m/s², as the director aims its throws into the
   * wind it feels; a 3 into a 10 m/s² wind leaves the palm moving 2.5 m/s more sideways. 0, the
   * default: no draw, aimed as without wind (the episodes stay).
   */
  ownThrowWindMps2: number;
}

/** A ballistic velocity with a release-noise draw on it. */
function noisy(
  v: { vx: number; vy: number },
  zSpeed: number,
  zAngle: number,
  scale: number,
): { vx: number; vy: number } {
  const [vx, vy] = noisyReleaseVelocity([v.vx, v.vy], zSpeed, zAngle, scale);
  return { vx, vy };
}

/** ± jitter of the hand angle about neutral in a drawn arm state, rad (throw starts: default). */
const HAND_ANGLE_SPREAD_RAD = 0.35;

/** Values 1 and 3-11, the higher ones rarer, as the director's patterns use them. */
export function defaultTaskDistribution(): TaskDistribution {
  return {
    // No 2: the director holds a 2 (no throw); add it with `values` for a low same-hand toss.
    values: [1, 3, 4, 5, 6, 7, 8, 9, 10, 11],
    valueWeights: [1, 2, 1.5, 1.5, 1.2, 1.2, 1, 1, 0.6, 0.6],
    handPeriodS: [0.4, 0.6],
    dwellRatio: [0.6, 0.8],
    dwellRatioValue1: [0.15, 0.25],
    windProbability: 0.4,
    maxWindMps2: 2,
    windCompensation: [0.8, 1],
    maxWindDriftM: 0.12,
    landingNoiseM: 0.08,
    airTimeNoiseFraction: 0.04,
    leadTimeS: [0.12, 0.45],
    dwellLeftFraction: [0.6, 1.05],
    startPositionNoiseM: 0.05,
    catchEndSpreadM: 0.11,
    shortDwellFraction: 0.15,
    shortDwellS: [0.1, 0.2],
    throwWindProbability: 0,
    throwStartHandAngleRad: [-HAND_ANGLE_SPREAD_RAD, HAND_ANGLE_SPREAD_RAD],
    throwStartHeightM: [-0.03, 0.03],
    throwStartVxMps: [-0.6, 0.6],
    throwStartVyMps: [-2.5, 0.8],
    throwStartWristSpeedRadPerS: 0,
    throwStartSpreadProbability: 1,
    maxThrowSpeedMps: 0,
    releaseNoiseScale: 0,
    ownThrowWindMps2: 0,
  };
}

/** The default distribution, for the throw starts outside a spread (throwStartSpreadProbability). */
const DEFAULT_TASK: Readonly<TaskDistribution> = defaultTaskDistribution();

/** Defaults overridden by `partial`; giving `values` without weights means equal weights. */
export function resolveTaskDistribution(partial: Partial<TaskDistribution> = {}): TaskDistribution {
  const t = { ...defaultTaskDistribution(), ...partial };
  if (partial.values && !partial.valueWeights) delete t.valueWeights;
  return t;
}

/** Messages for keys of a partial distribution (from a config) that are not distribution fields. */
export function taskKeyProblems(partial: unknown, where = 'task'): string[] {
  if (partial === undefined) return [];
  if (typeof partial !== 'object' || partial === null || Array.isArray(partial))
    return [`${where} must be an object`];
  const known = Object.keys(defaultTaskDistribution());
  return Object.keys(partial)
    .filter((k) => !known.includes(k))
    .map((k) => `${where}.${k} is not a task distribution field (known: ${known.join(', ')})`);
}

/** Messages for a distribution that cannot be sampled; empty when usable. */
export function validateTaskDistribution(t: TaskDistribution): string[] {
  const out: string[] = [];
  if (t.values.length === 0) out.push('task.values is empty');
  for (const v of t.values)
    if (!Number.isInteger(v) || v < 1 || v > 15)
      out.push(`task.values: ${v} is not a throw value in 1..15`);
  if (t.valueWeights && t.valueWeights.length !== t.values.length)
    out.push('task.valueWeights must have one weight per value');
  // A [lo, hi] pair of numbers, lo at least `min` when the field has one.
  const range = (name: string, r: [number, number], min?: number) => {
    const pair = Array.isArray(r) && r.length === 2 && Number.isFinite(r[0]) && r[1] >= r[0];
    if (!pair || (min !== undefined && !(r[0] >= min)))
      out.push(
        `task.${name} must be [lo, hi] with ${min === undefined ? '' : `${min} <= `}lo <= hi`,
      );
  };
  const probability = (name: string, x: number) => {
    if (!(x >= 0 && x <= 1)) out.push(`task.${name} must be in [0, 1], got ${x}`);
  };
  range('handPeriodS', t.handPeriodS, 0.1);
  range('dwellRatio', t.dwellRatio, 0);
  range('leadTimeS', t.leadTimeS, 0.02);
  range('dwellLeftFraction', t.dwellLeftFraction, 0.05);
  range('shortDwellS', t.shortDwellS, 0.02);
  probability('shortDwellFraction', t.shortDwellFraction);
  probability('throwWindProbability', t.throwWindProbability);
  range('throwStartHandAngleRad', t.throwStartHandAngleRad);
  range('throwStartHeightM', t.throwStartHeightM);
  range('throwStartVxMps', t.throwStartVxMps);
  range('throwStartVyMps', t.throwStartVyMps);
  if (!(t.throwStartWristSpeedRadPerS >= 0))
    out.push(`task.throwStartWristSpeedRadPerS must be >= 0, got ${t.throwStartWristSpeedRadPerS}`);
  probability('throwStartSpreadProbability', t.throwStartSpreadProbability);
  if (!(t.maxThrowSpeedMps >= 0))
    out.push(`task.maxThrowSpeedMps must be >= 0 (0: no cap), got ${t.maxThrowSpeedMps}`);
  if (!(t.ownThrowWindMps2 >= 0))
    out.push(`task.ownThrowWindMps2 must be >= 0 (0: none), got ${t.ownThrowWindMps2}`);
  if (!(t.releaseNoiseScale >= 0 && t.releaseNoiseScale <= MAX_NOISE_SCALE))
    out.push(
      `task.releaseNoiseScale must be from 0 to ${MAX_NOISE_SCALE}, got ${t.releaseNoiseScale}`,
    );
  return out;
}

function pickValue(rng: Rng, t: TaskDistribution): number {
  const w = t.valueWeights ?? t.values.map(() => 1);
  let total = 0;
  for (const x of w) total += x;
  let r = rng() * total;
  for (let i = 0; i < t.values.length; i++) {
    r -= w[i];
    if (r < 0) return t.values[i];
  }
  return t.values[t.values.length - 1];
}

/** A def point of `arm` in world coordinates (same rule as JugglerWorld.nominal*Point). */
export function armPointInWorld(def: JugglerDef, arm: Hand, p: ArmPoint): { x: number; y: number } {
  const sign = arm === 0 ? 1 : -1;
  return { x: -sign * def.shoulderHalfWidthM + sign * p.x, y: def.shoulderHeightM + p.y };
}

/** Rhythm of one throw: value, hand period, dwell ratio and the thesis eq. 2.1 air time. */
export interface ThrowRhythm {
  value: number;
  handPeriodS: number;
  dwellRatio: number;
  airTimeS: number;
}

/** Draws of a rhythm before giving up on `maxThrowSpeedMps` (then the last draw is kept). */
const RHYTHM_DRAWS = 100;

/** A rhythm within the distribution's speed cap (see `maxThrowSpeedMps`). */
export function sampleRhythm(rng: Rng, t: TaskDistribution, gravityMps2: number): ThrowRhythm {
  let r = drawRhythm(rng, t);
  if (t.maxThrowSpeedMps > 0)
    for (let i = 1; i < RHYTHM_DRAWS && (gravityMps2 * r.airTimeS) / 2 > t.maxThrowSpeedMps; i++)
      r = drawRhythm(rng, t);
  return r;
}

function drawRhythm(rng: Rng, t: TaskDistribution): ThrowRhythm {
  const value = pickValue(rng, t);
  const handPeriodS = uniform(rng, t.handPeriodS[0], t.handPeriodS[1]);
  const d = value === 1 ? t.dwellRatioValue1 : t.dwellRatio;
  const dwellRatio = uniform(rng, d[0], d[1]);
  return { value, handPeriodS, dwellRatio, airTimeS: airTimeS(value, handPeriodS, dwellRatio) };
}

/** An arm state in the arm's anatomical angles and speeds. */
export interface ArmStart {
  anglesRad: Float64Array;
  speedsRadPerS: Float64Array;
}

/**
 * An arm state with the palm near `point` (± noise) moving at about (vx, vy) (arm frame):
 * analytic IK with a jittered hand angle, joint speeds from the damped pseudo-inverse.
 */
export function sampleArmState(
  rng: Rng,
  def: JugglerDef,
  point: ArmPoint,
  noiseM: number,
  vx: number,
  vy: number,
  handAngleRad: [number, number] = [-HAND_ANGLE_SPREAD_RAD, HAND_ANGLE_SPREAD_RAD],
): ArmStart {
  const len = armLengths(def);
  const q = new Float64Array(3);
  solvePalmIk(
    len,
    point.x + uniform(rng, -noiseM, noiseM),
    point.y + uniform(rng, -noiseM, noiseM),
    NEUTRAL_HAND_ANGLE_RAD + uniform(rng, handAngleRad[0], handAngleRad[1]),
    q,
  );
  for (let k = 0; k < 3; k++)
    q[k] = Math.min(def.joints[k].upperRad, Math.max(def.joints[k].lowerRad, q[k]));
  const qd = new Float64Array(3);
  jointSpeedsForPalmVelocity(len, q, vx, vy, [1, 1, 3], 0.05, qd);
  return { anglesRad: q, speedsRadPerS: qd };
}

/** One catch episode for the right arm (arm 0) of a right-arm world, all in the world frame. */
export interface CatchTask {
  rhythm: ThrowRhythm;
  /** The hand that threw the incoming ball: 0 = this (right) hand for even values, 1 = other. */
  fromArm: Hand;
  windMps2: number;
  /** Ball state at the episode start, world frame. */
  ball: { x: number; y: number; vx: number; vy: number };
  /** Seconds from the episode start to the nominal catch (the ball crossing the catch point). */
  timeToCatchS: number;
  arm: ArmStart;
}

/** Samples an incoming ball for the right arm and the post-throw arm state it meets. */
export function sampleCatchTask(rng: Rng, def: JugglerDef, t: TaskDistribution): CatchTask {
  const rhythm = sampleRhythm(rng, t, def.gravityMps2);
  const fromArm: Hand = rhythm.value % 2 === 1 ? 1 : 0;
  const wind = rng() < t.windProbability ? uniform(rng, -t.maxWindMps2, t.maxWindMps2) : 0;
  const comp = uniform(rng, t.windCompensation[0], t.windCompensation[1]);
  const release = armPointInWorld(def, fromArm, def.throwPoint);
  const catchPt = armPointInWorld(def, 0, def.catchPoint);
  const tAir =
    rhythm.airTimeS * (1 + uniform(rng, -t.airTimeNoiseFraction, t.airTimeNoiseFraction));
  const landX = catchPt.x + uniform(rng, -t.landingNoiseM, t.landingNoiseM);
  const landY = catchPt.y + uniform(rng, -0.5 * t.landingNoiseM, 0.5 * t.landingNoiseM);
  // The thrower aims into the wind; the drift it leaves uncompensated (capped: beyond a few cm
  // no arm could reach the ball) shifts the landing point.
  const drift = (1 - comp) * 0.5 * wind * tAir * tAir;
  const residual = Math.max(-t.maxWindDriftM, Math.min(t.maxWindDriftM, drift));
  const aimed = ballisticVelocity(
    release.x,
    release.y,
    landX + residual,
    landY,
    tAir,
    def.gravityMps2,
    wind,
  );
  // Drawn only when enabled, so that the default distribution's episodes stay as they were.
  const v =
    t.releaseNoiseScale > 0
      ? noisy(aimed, cappedNormal(rng), cappedNormal(rng), t.releaseNoiseScale)
      : aimed;

  // Start `lead` before the nominal catch, but not before the ball leaves the thrower's hand.
  const lead = Math.min(uniform(rng, t.leadTimeS[0], t.leadTimeS[1]), tAir - def.controlDtS);
  const te = tAir - lead;
  const ball = {
    x: release.x + v.vx * te + 0.5 * wind * te * te,
    y: release.y + v.vy * te - 0.5 * def.gravityMps2 * te * te,
    vx: v.vx + wind * te,
    vy: v.vy - def.gravityMps2 * te,
  };
  // Post-throw arm: the hand just released its own throw (a value from the same distribution)
  // and still moves with a part of that release velocity, palm near the release point.
  const own = sampleRhythm(rng, t, def.gravityMps2);
  const ownDest = armPointInWorld(def, own.value % 2 === 1 ? 1 : 0, def.catchPoint);
  const ownRelease = armPointInWorld(def, 0, def.throwPoint);
  // Drawn only when enabled, so that the default distribution's episodes stay as they were.
  const ownWind =
    t.ownThrowWindMps2 > 0 ? uniform(rng, -t.ownThrowWindMps2, t.ownThrowWindMps2) : 0;
  const vOwn = ballisticVelocity(
    ownRelease.x,
    ownRelease.y,
    ownDest.x,
    ownDest.y,
    own.airTimeS,
    def.gravityMps2,
    ownWind,
  );
  const keep = uniform(rng, 0.2, 1);
  // World x of the right arm is already its arm frame's x (medial = +x).
  const arm = sampleArmState(
    rng,
    def,
    def.throwPoint,
    t.startPositionNoiseM,
    keep * vOwn.vx + uniform(rng, -0.5, 0.5),
    keep * vOwn.vy + uniform(rng, -0.5, 0.5),
  );
  return { rhythm, fromArm, windMps2: wind, ball, timeToCatchS: lead, arm };
}

/** One throw episode for the right arm: the wanted release and the post-catch arm state. */
export interface ThrowTask {
  rhythm: ThrowRhythm;
  /** Destination hand: the other (1) for odd values, this one (0) for even ones. */
  toArm: Hand;
  /** Seconds until the automatic release. */
  timeLeftS: number;
  /** Wanted release velocity, world frame, m/s (thesis eq. 2.2-2.3 toward the catch point). */
  wantedVx: number;
  wantedVy: number;
  /** The wind the wanted velocity aims into, m/s² (0 without; the env's ball feels none). */
  windMps2: number;
  arm: ArmStart;
}

/**
 * The most time before the release a throw episode of `t` starts with, s: the throw policy has
 * never seen more. The director holds a ball until its release is this close (a slow tempo's long
 * dwell), so that what it asks of the throw stays inside what the throw trained on.
 */
export function longestThrowTimeLeftS(t: TaskDistribution, controlDtS: number): number {
  let ratio = 0;
  if (t.values.includes(1)) ratio = t.dwellRatioValue1[1];
  if (t.values.some((v) => v !== 1)) ratio = Math.max(ratio, t.dwellRatio[1]);
  let left = t.handPeriodS[1] * ratio * t.dwellLeftFraction[1];
  if (t.shortDwellFraction > 0 && t.values.some((v) => v >= 3))
    left = Math.max(left, t.shortDwellS[1]);
  return wholeStepsLeftS(left, controlDtS);
}

/** A throw's time before its release in whole control steps, at least two, s. */
function wholeStepsLeftS(leftS: number, controlDtS: number): number {
  return Math.max(2 * controlDtS, Math.round(leftS / controlDtS) * controlDtS);
}

export function sampleThrowTask(rng: Rng, def: JugglerDef, t: TaskDistribution): ThrowTask {
  const rhythm = sampleRhythm(rng, t, def.gravityMps2);
  const toArm: Hand = rhythm.value % 2 === 1 ? 1 : 0;
  const release = armPointInWorld(def, 0, def.throwPoint);
  const dest = armPointInWorld(def, toArm, def.catchPoint);
  // Only drawn when enabled, so that the default distribution's episodes stay as they were.
  const wind =
    t.throwWindProbability > 0 && rng() < t.throwWindProbability
      ? uniform(rng, -t.maxWindMps2, t.maxWindMps2)
      : 0;
  const v = ballisticVelocity(
    release.x,
    release.y,
    dest.x,
    dest.y,
    rhythm.airTimeS,
    def.gravityMps2,
    wind,
  );
  const dwell = rhythm.handPeriodS * rhythm.dwellRatio;
  const f = uniform(rng, t.dwellLeftFraction[0], t.dwellLeftFraction[1]);
  const afterOne = rhythm.value >= 3 && rng() < t.shortDwellFraction;
  const left = afterOne ? uniform(rng, t.shortDwellS[0], t.shortDwellS[1]) : dwell * f;
  const timeLeftS = wholeStepsLeftS(left, def.controlDtS);
  // Post-catch arm: palm on the catching line near the catch point, pushed down by the ball it
  // just caught (or still at rest after a soft catch, or already lifting it).
  // Drawn only when it is a real mixture, so that the default distribution's episodes stay.
  const p = t.throwStartSpreadProbability;
  const st = p >= 1 || rng() < p ? t : DEFAULT_TASK;
  const start = {
    x: def.catchPoint.x + uniform(rng, -t.catchEndSpreadM, t.catchEndSpreadM),
    y: def.catchPoint.y + uniform(rng, st.throwStartHeightM[0], st.throwStartHeightM[1]),
  };
  const vx = uniform(rng, st.throwStartVxMps[0], st.throwStartVxMps[1]);
  const vy = uniform(rng, st.throwStartVyMps[0], st.throwStartVyMps[1]);
  const arm = sampleArmState(rng, def, start, 0, vx, vy, st.throwStartHandAngleRad);
  const wrist = st.throwStartWristSpeedRadPerS;
  if (wrist > 0) arm.speedsRadPerS[2] += uniform(rng, -wrist, wrist);
  return { rhythm, toArm, timeLeftS, wantedVx: v.vx, wantedVy: v.vy, windMps2: wind, arm };
}
