// The body's measured reach: the fastest release the arm can make in a throw's direction within
// a given time from the post-catch pose, found by optimising the joint targets of the stroke
// directly (cross-entropy method over a piecewise-constant action sequence in the throw env), so
// that no policy or controller decides it. The verdict's "beyond reach" comes from this table.
// The same search, minimising the aimed error instead, measures how precise a fast throw can be
// (measurePrecision): so that a learned throw's imprecision is not mistaken for the body's.
import { defaultJugglerDef, type JugglerDef } from '../sim/def';
import { mulberry32, normal } from '../sim/random';
import { ThrowEnv } from './throwEnv';

export interface ReachCase {
  /** Throw value whose direction is measured (an 11 to the other hand, a 10 to the same one). */
  value: number;
  /** Time from the catch to the release, s (the throw env's time left at the start). */
  timeLeftS: number;
}

export interface ReachResult extends ReachCase {
  /** Fastest release speed found along the throw's wanted direction, m/s. */
  reachMps: number;
  /** Sideways part of that release relative to its speed (kept below 2 %). */
  sidewaysFraction: number;
  /** Episodes the search ran. */
  episodes: number;
  /** The stroke that made it: `segments` × 3 joint targets in [-1, 1] (replayStroke). */
  stroke: number[];
}

export interface ReachSearch {
  /** Piecewise-constant segments of the action sequence. */
  segments: number;
  population: number;
  elites: number;
  iterations: number;
  seed: number;
}

export const DEFAULT_REACH_SEARCH: ReachSearch = {
  segments: 6,
  population: 64,
  elites: 8,
  iterations: 40,
  seed: 1,
};

/** Releases counted: within this distance of the throw point, m (the RL throw's are 3-5 cm off). */
export const MAX_RELEASE_OFFSET_M = 0.1;

/** Strokes counted: sideways speed below this share of the speed along the wanted direction. */
export const MAX_SIDEWAYS = 0.02;

/** A sideways error this large (relative) costs as much as the speed it comes with. */
const SIDEWAYS_WEIGHT = 3;

/**
 * The fastest stroke `reachTable()` found (2026-12-15, docs/RESULTS.md "Physics"): an 11's
 * direction, 0.2 s from the catch, released 14.10 m/s along it, 1.7 % sideways, 9.96 cm from the
 * throw point. BODY_REACH_MPS (src/control/director/targets.ts) is this speed; the test
 * tests/env/bodyReach.test.ts replays the stroke, so the figure cannot outlive the body it was
 * measured on.
 */
export const REACH_WITNESS = {
  value: 11,
  timeLeftS: 0.2,
  segments: 6,
  stroke: [
    -0.9084, 0.5224, 0.2984, 0.548, -0.2458, -0.0371, 0.7312, 0.1262, -0.3645, 0.7129, -1.2571,
    -0.4554, 0.1545, 0.8422, -0.34, -1.4983, 1.1632, 1.031,
  ],
} as const;

/** A throw env whose every episode is one throw: `value` at this tempo, `leftFraction` of the dwell
 * left, from rest at the catch point (no spread of the start). */
function strokeEnv(
  value: number,
  handPeriodS: number,
  dwellRatio: number,
  leftFraction: number,
  def: JugglerDef,
): ThrowEnv {
  return new ThrowEnv({
    def,
    task: {
      values: [value],
      handPeriodS: [handPeriodS, handPeriodS],
      dwellRatio: [dwellRatio, dwellRatio],
      dwellRatioValue1: [dwellRatio, dwellRatio],
      dwellLeftFraction: [leftFraction, leftFraction],
      shortDwellFraction: 0,
      catchEndSpreadM: 0,
    },
    rewards: { effort: 0 },
  });
}

function reachEnv(c: ReachCase, def: JugglerDef): ThrowEnv {
  // The time left is the dwell: dwell ratio = time left / hand period.
  return strokeEnv(c.value, 0.5, c.timeLeftS / 0.5, 1, def);
}

/** The release step's info of one stroke (piecewise-constant joint targets, `segments` × 3). */
function runStroke(
  env: ThrowEnv,
  timeLeftS: number,
  stroke: ArrayLike<number>,
  segments: number,
): Record<string, number | boolean | string> | null {
  const steps = Math.max(1, Math.round(timeLeftS / env.def.controlDtS));
  const action = new Float32Array(3);
  env.reset({ seed: 7 });
  for (let k = 0; ; k++) {
    const seg = Math.min(segments - 1, Math.floor((k * segments) / steps));
    for (let j = 0; j < 3; j++) action[j] = Math.max(-1, Math.min(1, stroke[seg * 3 + j]));
    const r = env.step(action);
    if (r.terminated) return r.info.released ? r.info : null;
  }
}

/**
 * Cross-entropy search over `dims` numbers from a zero mean: each iteration draws a population,
 * keeps the elites by `score` and refits mean and spread to them (the spread at least
 * `minSigma`). `score` sees every sample, so the caller keeps its own best. Returns the samples run.
 */
function crossEntropySearch(
  dims: number,
  search: ReachSearch,
  minSigma: number,
  score: (p: Float64Array) => number,
): number {
  const rng = mulberry32(search.seed);
  const mean = new Float64Array(dims);
  const sigma = new Float64Array(dims).fill(0.6);
  const pop = Array.from({ length: search.population }, () => new Float64Array(dims));
  for (let it = 0; it < search.iterations; it++) {
    const scored = pop.map((p) => {
      for (let d = 0; d < dims; d++) p[d] = mean[d] + sigma[d] * normal(rng);
      return { p: Float64Array.from(p), score: score(p) };
    });
    scored.sort((a, b) => b.score - a.score);
    const elite = scored.slice(0, search.elites);
    for (let d = 0; d < dims; d++) {
      let m = 0;
      for (const e of elite) m += e.p[d];
      m /= elite.length;
      let v = 0;
      for (const e of elite) v += (e.p[d] - m) ** 2;
      mean[d] = m;
      sigma[d] = Math.max(minSigma, Math.sqrt(v / elite.length));
    }
  }
  return search.iterations * search.population;
}

export interface StrokeOutcome {
  /** Release speed along the wanted direction, m/s (0 when it does not count). */
  speed: number;
  /** Sideways speed relative to `speed`. */
  sideways: number;
  /** Release point's distance from the throw point, m. */
  offsetM: number;
  /** What the search maximises: speed less the sideways part, a far release penalised. */
  score: number;
}

/** Runs one stroke (piecewise-constant joint targets, `segments` × 3) in the reach env. */
export function replayStroke(
  env: ThrowEnv,
  c: ReachCase,
  stroke: ArrayLike<number>,
  segments: number,
): StrokeOutcome {
  const info = runStroke(env, c.timeLeftS, stroke, segments);
  if (!info) return { speed: 0, sideways: 1, offsetM: Infinity, score: -Infinity };
  const task = env.episode!;
  const wx = task.wantedVx;
  const wy = task.wantedVy;
  const n = Math.hypot(wx, wy);
  const vx = Number(info.releaseVx);
  const vy = Number(info.releaseVy);
  const along = (vx * wx + vy * wy) / n;
  const side = Math.abs(vx * wy - vy * wx) / n;
  const offsetM = Number(info.positionErrorM);
  const score = along - SIDEWAYS_WEIGHT * side;
  // A release far from the throw point is no throw of this pattern: it does not count.
  if (offsetM > MAX_RELEASE_OFFSET_M)
    return { speed: 0, sideways: 1, offsetM, score: score - 100 * offsetM };
  return { speed: along, sideways: side / Math.max(1e-9, along), offsetM, score };
}

/** Best release speed along the wanted direction of `c`, from rest at the catch point. */
export function measureReach(
  c: ReachCase,
  search: ReachSearch = DEFAULT_REACH_SEARCH,
  def: JugglerDef = defaultJugglerDef(),
): ReachResult {
  const env = reachEnv(c, def);
  let best = { speed: 0, sideways: 1, stroke: [] as number[] };
  const episodes = crossEntropySearch(search.segments * 3, search, 0.02, (p) => {
    const r = replayStroke(env, c, p, search.segments);
    if (r.sideways < MAX_SIDEWAYS && r.speed > best.speed)
      best = { speed: r.speed, sideways: r.sideways, stroke: Array.from(p) };
    return r.score;
  });
  return {
    ...c,
    reachMps: best.speed,
    sidewaysFraction: best.sideways,
    episodes,
    stroke: best.stroke,
  };
}

/** A throw whose best precision is measured: a value at a tempo, `timeLeftS` from rest at the catch point. */
export interface PrecisionCase {
  value: number;
  handPeriodS: number;
  dwellRatio: number;
  timeLeftS: number;
}

export interface PrecisionResult extends PrecisionCase {
  /** Wanted release speed of the case, m/s. */
  wantedMps: number;
  /** Smallest aimed relative error found (the throw env's `aimedVelocityError`). */
  aimedError: number;
  /** Its miss at the catch time, m (the throw env's `landingMissM`). */
  landingMissM: number;
  /** Its release point's distance from the throw point, m (at most PRECISION_MAX_OFFSET_M). */
  offsetM: number;
  episodes: number;
  /** The stroke, `segments` × 3 joint targets (precisionOutcome replays it). */
  stroke: number[];
}

/** Strokes counted by the precision search: released within this of the throw point, m (the RL
 * throw's releases are 4-5 cm off). */
export const PRECISION_MAX_OFFSET_M = 0.05;

export const DEFAULT_PRECISION_SEARCH: ReachSearch = {
  segments: 6,
  population: 96,
  elites: 10,
  iterations: 200,
  seed: 3,
};

/**
 * The most precise stroke `measurePrecision` found (2026-12-16, docs/RESULTS.md "Tempo
 * coverage"): an 11 at a 0.55 s hand period and dwell 0.7 (12.95 m/s wanted, the speed of a 7 at
 * 0.9 s), 0.3 s from rest at the catch point, aimed error 0.004 %, 1.4 mm at the catch time,
 * released 5.0 cm from the throw point. tests/env/bodyReach.test.ts replays it.
 */
export const PRECISION_WITNESS = {
  case: { value: 11, handPeriodS: 0.55, dwellRatio: 0.7, timeLeftS: 0.3 },
  segments: 6,
  stroke: [
    -0.0889, -0.3035, 0.2625, -0.2814, -0.906, -0.8387, 0.4429, -0.413, 0.1888, 0.0893, -0.1023,
    0.2938, 0.3773, -0.5666, -0.8018, -0.1937, 1.1646, 1.0433,
  ],
} as const;

function precisionEnv(c: PrecisionCase, def: JugglerDef): ThrowEnv {
  return strokeEnv(
    c.value,
    c.handPeriodS,
    c.dwellRatio,
    c.timeLeftS / (c.handPeriodS * c.dwellRatio),
    def,
  );
}

/** Aimed error, landing miss and release offset of one stroke of a precision case. */
export function precisionOutcome(
  c: PrecisionCase,
  stroke: ArrayLike<number>,
  segments: number,
  def: JugglerDef = defaultJugglerDef(),
  env: ThrowEnv = precisionEnv(c, def),
): { aimedError: number; landingMissM: number; offsetM: number; wantedMps: number } {
  const info = runStroke(env, c.timeLeftS, stroke, segments);
  const task = env.episode!;
  const wantedMps = Math.hypot(task.wantedVx, task.wantedVy);
  if (!info) return { aimedError: Infinity, landingMissM: Infinity, offsetM: Infinity, wantedMps };
  return {
    aimedError: Number(info.aimedVelocityError),
    landingMissM: Number(info.landingMissM),
    offsetM: Number(info.positionErrorM),
    wantedMps,
  };
}

/**
 * The most precise stroke the body makes for `c`: a cross-entropy search that minimises the aimed
 * error of strokes released within PRECISION_MAX_OFFSET_M of the throw point. No policy or
 * controller is involved, so what it finds is a precision this body has (a search can miss better).
 */
export function measurePrecision(
  c: PrecisionCase,
  search: ReachSearch = DEFAULT_PRECISION_SEARCH,
  def: JugglerDef = defaultJugglerDef(),
): PrecisionResult {
  const env = precisionEnv(c, def);
  // The case's wanted speed is the same in every episode: reported even if no stroke counts.
  let wantedMps = 0;
  let best = {
    aimedError: Infinity,
    landingMissM: Infinity,
    offsetM: Infinity,
    stroke: [] as number[],
  };
  const episodes = crossEntropySearch(search.segments * 3, search, 0.002, (p) => {
    const r = precisionOutcome(c, p, search.segments, def, env);
    wantedMps = r.wantedMps;
    const inside = r.offsetM <= PRECISION_MAX_OFFSET_M;
    if (inside && r.aimedError < best.aimedError) {
      const { aimedError, landingMissM, offsetM } = r;
      best = { aimedError, landingMissM, offsetM, stroke: Array.from(p) };
    }
    return -(Math.min(r.aimedError, 10) + (inside ? 0 : 1));
  });
  return { ...c, ...best, wantedMps, episodes };
}

/** Replays a stored stroke of a reach case (the witness of a figure). */
export function strokeOutcome(
  c: ReachCase,
  stroke: ArrayLike<number>,
  segments: number,
  def: JugglerDef = defaultJugglerDef(),
): StrokeOutcome {
  return replayStroke(reachEnv(c, def), c, stroke, segments);
}

/** Times from the catch to the release that the reach table measures, s (shortest first). */
export const REACH_TIMES_LEFT_S: readonly number[] = [0.1, 0.15, 0.2, 0.3, 0.4, 0.5];

/**
 * The measurement behind BODY_REACH_MPS: every case of `timesLeftS` × an 11 to the other hand and
 * a 10 to the same one, the best of `seeds` searches each, and the fastest stroke of all.
 */
export function reachTable(
  timesLeftS: readonly number[] = REACH_TIMES_LEFT_S,
  seeds: number[] = [1, 2, 3, 4],
  search: Omit<ReachSearch, 'seed'> = { segments: 6, population: 128, elites: 12, iterations: 60 },
): { rows: ReachResult[]; fastest: ReachResult } {
  const rows: ReachResult[] = [];
  for (const timeLeftS of timesLeftS)
    for (const value of [11, 10]) {
      const runs = seeds.map((seed) => measureReach({ value, timeLeftS }, { ...search, seed }));
      rows.push(runs.reduce((a, b) => (b.reachMps > a.reachMps ? b : a)));
    }
  return { rows, fastest: rows.reduce((a, b) => (b.reachMps > a.reachMps ? b : a)) };
}
