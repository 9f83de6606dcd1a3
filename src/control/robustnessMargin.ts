// The robustness margin (issue 12): the largest execution-noise scale at which a pattern sustains a
// fixed time in every one of several seeds, found by doubling or halving from the human default
// and then bisecting on a log scale; with its bracket and the first failure just beyond it. Pure:
// the juggle itself is a function handed in (feasibilityReport.ts gives the physics one).
import type { DropCause } from './verdictDiagnosis';
import { HUMAN_EXECUTION_NOISE, MAX_NOISE_SCALE } from './executionNoise';

export interface MarginSettings {
  /** Simulated seconds each seed must sustain. */
  sustainS: number;
  /** The seeds of the execution noise; a scale counts as sustained only when all of them are. */
  seeds: number[];
  /** Bisection steps once the margin is bracketed (each halves the bracket's log width). */
  bisectSteps: number;
  /** The first scale tried, doubled or halved from there: the human default, 1. */
  startScale: number;
  /** No scale above this is tried: a pattern that sustains it has a margin of at least this. */
  maxScale: number;
  /** No scale below this is tried, but 0: below it, the margin is only said to be below it. */
  minScale: number;
}

/** Why one seed's run did not sustain. */
export interface TrialFailure {
  scale: number;
  seed: number;
  /** Simulated time of the first drop (or of the fault), s. */
  timeS: number;
  /** The drop diagnosis's cause, 'fault' for a simulation fault, 'policy failed' when replaced. */
  cause: DropCause | 'fault' | 'policy failed';
  /** Value of the throw that dropped, when a throw did. */
  throwValue: number | null;
  message: string;
}

/** What one run (one scale, one seed) gave. */
export type TrialOutcome = { sustained: true } | { sustained: false; failure: TrialFailure };

/** Runs the pattern at `scale` with `seed` for the margin's sustain time. */
export type TrialRunner = (scale: number, seed: number) => Promise<TrialOutcome>;

/** One scale tried: sustained in every seed, or the first seed that failed (the rest not run). */
export interface MarginTrial {
  scale: number;
  sustained: boolean;
  seedsRun: number;
  failure: TrialFailure | null;
}

export interface Margin {
  /** The largest scale tried that sustained in every seed (0 when none did, even 0 itself). */
  scale: number;
  /** The smallest scale tried that failed: the bracket is [scale, upper]; null: none failed. */
  upper: number | null;
  /** Sustained at the human default (scale 1). */
  sustainsAtHuman: boolean;
  /** Dropped even without noise (scale 0): the margin says nothing about noise then. */
  dropsWithoutNoise: boolean;
  /** The first failure at `upper`: which throw, when and why. */
  failure: TrialFailure | null;
  /** Every scale tried, in order. */
  trials: MarginTrial[];
}

/** The most scales `findMargin` tries with these settings (for a progress bar's total). */
export function maxMarginTrials(s: MarginSettings): number {
  const up = Math.ceil(Math.log2(s.maxScale / s.startScale));
  const down = Math.ceil(Math.log2(s.startScale / s.minScale)) + 1; // and scale 0
  return 1 + Math.max(up, down) + s.bisectSteps;
}

/** Why these settings cannot give a margin, or null. */
export function checkMarginSettings(s: MarginSettings): string | null {
  if (!(Number.isFinite(s.sustainS) && s.sustainS >= 0.5 && s.sustainS <= 600))
    return `margin sustain time must be 0.5 to 600 s, got ${s.sustainS}`;
  if (!(s.seeds.length >= 1 && s.seeds.length <= 32))
    return `margin seeds: give 1 to 32 seeds, got ${s.seeds.length}`;
  if (!(Number.isInteger(s.bisectSteps) && s.bisectSteps >= 0 && s.bisectSteps <= 10))
    return `margin bisection steps must be a whole number from 0 to 10, got ${s.bisectSteps}`;
  if (!(s.minScale > 0 && s.minScale <= s.startScale && s.startScale <= s.maxScale))
    return `margin scales must satisfy 0 < min <= start <= max, got ${s.minScale}, ${s.startScale}, ${s.maxScale}`;
  if (!(s.maxScale <= MAX_NOISE_SCALE))
    return `the largest margin scale must be at most ${MAX_NOISE_SCALE} (the noise model's limit), got ${s.maxScale}`;
  return null;
}

/**
 * Bisects the margin. The same seeds are used at every scale, and a scale's draws are the same
 * standard normals scaled (executionNoise.ts), so a larger scale is the same run with larger
 * errors; that the outcome is monotonic in the scale is assumed, not guaranteed.
 */
export async function findMargin(
  run: TrialRunner,
  s: MarginSettings,
  onTrial: (t: MarginTrial) => void = () => {},
): Promise<Margin> {
  const trials: MarginTrial[] = [];
  const failures = new Map<number, TrialFailure>();
  const tryScale = async (scale: number): Promise<boolean> => {
    let seedsRun = 0;
    let failure: TrialFailure | null = null;
    for (const seed of s.seeds) {
      seedsRun++;
      const o = await run(scale, seed);
      if (!o.sustained) {
        failure = o.failure;
        break;
      }
    }
    const t = { scale, sustained: failure === null, seedsRun, failure };
    trials.push(t);
    if (failure) failures.set(scale, failure);
    onTrial(t);
    return failure === null;
  };
  let lo: number | null = null;
  let hi: number | null = null;
  // Bracket: double up from the start while it sustains, halve down while it fails.
  for (let scale = s.startScale; ;) {
    if (await tryScale(scale)) {
      lo = scale;
      if (hi !== null || scale >= s.maxScale) break;
      scale = Math.min(s.maxScale, scale * 2);
    } else {
      hi = scale;
      if (lo !== null || scale <= s.minScale) break;
      scale = Math.max(s.minScale, scale / 2);
    }
  }
  let dropsWithoutNoise = false;
  if (lo === null) {
    if (await tryScale(0)) lo = 0;
    else {
      dropsWithoutNoise = true;
      hi = 0;
    }
  }
  // Bisect on a log scale (the scales a bracket spans differ by factors, not by steps).
  if (lo !== null && lo > 0 && hi !== null)
    for (let k = 0; k < s.bisectSteps; k++) {
      const mid = Math.sqrt(lo * hi);
      if (await tryScale(mid)) lo = mid;
      else hi = mid;
    }
  return {
    scale: lo ?? 0,
    upper: hi,
    sustainsAtHuman: lo !== null && lo >= 1,
    dropsWithoutNoise,
    failure: hi === null ? null : (failures.get(hi) ?? null),
    trials,
  };
}

function scaleText(x: number): string {
  return x >= 10 ? x.toFixed(0) : x >= 1 ? x.toFixed(1) : x.toFixed(2);
}

/** The throw spreads a margin stands for: what the pattern's throws need, one SD each. */
export function marginPrecision(scale: number): string {
  const n = HUMAN_EXECUTION_NOISE;
  const speed = 100 * scale * n.speedCv;
  const angle = (scale * n.angleSdRad * 180) / Math.PI;
  const timing = 1000 * scale * n.timingSdS;
  return `${speed.toFixed(speed < 1 ? 2 : 1)} % speed, ${angle.toFixed(angle < 1 ? 2 : 1)}° direction, ${timing.toFixed(timing < 10 ? 1 : 0)} ms timing`;
}

function failureText(f: TrialFailure | null): string {
  if (!f) return '';
  const what = f.throwValue !== null ? `the ${f.throwValue}s fail first (${f.cause})` : f.cause;
  return `; beyond it ${what}`;
}

/** The margin in words: "sustains at 1.8× human noise" or "drops at human noise: ...". */
export function marginWords(m: Margin): string {
  if (m.dropsWithoutNoise)
    return `drops even without execution noise${m.failure ? ` (${m.failure.cause})` : ''}`;
  const bracket = m.upper === null ? '' : ` (it drops at ${scaleText(m.upper)}×)`;
  if (m.upper === null) return `sustains at ${scaleText(m.scale)}× human noise or more`;
  if (m.sustainsAtHuman)
    return `sustains at ${scaleText(m.scale)}× human noise${bracket}${failureText(m.failure)}`;
  const need =
    m.scale > 0
      ? `its throws need ${marginPrecision(m.scale)} (1 SD); it sustains ${scaleText(m.scale)}× human noise`
      : `it sustains only below ${scaleText(m.upper)}× human noise`;
  return `drops at human noise: ${need}${m.scale > 0 ? bracket : ''}${failureText(m.failure)}`;
}

/** The compact form (badges, the embed): "1.8×", "≥ 4×", "< 0.12×", "drops". */
export function marginShort(m: Margin): string {
  if (m.dropsWithoutNoise) return 'drops';
  if (m.upper === null) return `≥ ${scaleText(m.scale)}×`;
  if (m.scale === 0) return `< ${scaleText(m.upper)}×`;
  return `${scaleText(m.scale)}×`;
}
