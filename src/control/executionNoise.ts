// Seeded execution noise: the juggler's motor variability at the release (docs/feasibility.md).
// A throw leaves with a speed off by a relative amount (signal-dependent noise: the SD grows with
// the speed), in a direction off by an angle, and at a time off its planned release. Every draw is
// a pure function of (seed, beat, hand): the same seed gives the same run bit for bit, and the
// draws do not depend on how often or in what order the director asks. Pure: no DOM, no physics.
import type { Hand } from '../siteswap/types';
import { mulberry32 } from '../sim/random';
import {
  cappedNormal,
  HUMAN_EXECUTION_NOISE,
  MAX_NOISE_SCALE,
  NOISE_CAP_SD,
  noisyReleaseVelocity,
  type ExecutionNoiseParams,
} from '../sim/releaseNoise';

export { HUMAN_EXECUTION_NOISE, MAX_NOISE_SCALE, NOISE_CAP_SD, type ExecutionNoiseParams };

/** The scale of the documented human default: HUMAN_EXECUTION_NOISE as it stands. */
export const HUMAN_NOISE_SCALE = 1;

/**
 * The noise scale the CLI's `juggle` and the app (page, embed, element) juggle with unless told
 * otherwise: the human default (issue 12). The library's session default stays 0, the perfect
 * machine (`defaultSessionOptions`), so an embedder gets the deterministic juggler unless it asks.
 */
export const USER_DEFAULT_NOISE_SCALE = HUMAN_NOISE_SCALE;

/** "human noise ×1.5", or "perfect machine" at scale 0: the scale in words. */
export function noiseScaleWords(scale: number): string {
  return scale === 0 ? 'perfect machine' : `human noise ×${Math.round(scale * 1000) / 1000}`;
}

/** "human noise ×1, seed 7", or "perfect machine, no execution noise": how a run was juggled. */
export function noiseWords(scale: number, seed: number): string {
  return scale === 0
    ? `${noiseScaleWords(0)}, no execution noise`
    : `${noiseScaleWords(scale)}, seed ${seed}`;
}

/** Why `scale` cannot be a noise scale, or null when it can. */
export function checkNoiseScale(scale: number): string | null {
  if (!(Number.isFinite(scale) && scale >= 0 && scale <= MAX_NOISE_SCALE))
    return `noise scale must be a number from 0 (none) to ${MAX_NOISE_SCALE} (1 = the human default), got ${scale}`;
  return null;
}

/** Why `seed` cannot be a noise seed, or null when it can. */
export function checkNoiseSeed(seed: number): string | null {
  if (!(Number.isInteger(seed) && seed >= 0 && seed <= 0xffffffff))
    return `seed must be a whole number from 0 to ${0xffffffff}, got ${seed}`;
  return null;
}

/** murmur3's 32-bit finaliser: spreads every input bit over the output. */
function fmix32(h: number): number {
  h ^= h >>> 16;
  h = Math.imul(h, 0x85ebca6b);
  h ^= h >>> 13;
  h = Math.imul(h, 0xc2b2ae35);
  h ^= h >>> 16;
  return h >>> 0;
}

const STREAM_VELOCITY = 1;
const STREAM_TIMING = 2;

export class ExecutionNoise {
  readonly params: Readonly<ExecutionNoiseParams>;

  constructor(
    /** 0 = none, 1 = the human default (HUMAN_EXECUTION_NOISE), up to MAX_NOISE_SCALE. */
    readonly scale: number,
    readonly seed: number,
    params: Readonly<ExecutionNoiseParams> = HUMAN_EXECUTION_NOISE,
  ) {
    const bad = checkNoiseScale(scale) ?? checkNoiseSeed(seed);
    if (bad) throw new RangeError(bad);
    this.params = params;
  }

  /** The generator of one throw's draws for one purpose: a function of seed, beat, hand, stream. */
  private rng(beat: number, hand: Hand, stream: number) {
    let h = fmix32(this.seed ^ 0x9e3779b9);
    h = fmix32(h ^ (beat | 0));
    h = fmix32(h ^ (hand * 16 + stream));
    return mulberry32(h);
  }

  /** Standard normal deviates (capped) behind one throw's release velocity: speed, angle. */
  velocityDeviates(beat: number, hand: Hand): [number, number] {
    const r = this.rng(beat, hand, STREAM_VELOCITY);
    const zSpeed = cappedNormal(r);
    const zAngle = cappedNormal(r);
    return [zSpeed, zAngle];
  }

  /**
   * The velocity a throw actually leaves with when the hand gives it `v`: speed × (1 + σ_v z₁),
   * direction turned by σ_θ z₂ (counter-clockwise positive), σ at this scale.
   */
  releaseVelocity(v: readonly [number, number], beat: number, hand: Hand): [number, number] {
    const [zSpeed, zAngle] = this.velocityDeviates(beat, hand);
    return noisyReleaseVelocity(v, zSpeed, zAngle, this.scale, this.params);
  }

  /**
   * How far a throw's release is off its planned time, s (positive: late). The director releases
   * between 10 ms control steps, so the release happens at the step nearest the offset time.
   */
  releaseOffsetS(beat: number, hand: Hand): number {
    const z = cappedNormal(this.rng(beat, hand, STREAM_TIMING));
    return this.scale * this.params.timingSdS * z;
  }
}

/** The noise for a session: null at scale 0, so the director runs exactly as without noise. */
export function createExecutionNoise(scale: number, seed: number): ExecutionNoise | null {
  return scale === 0 ? null : new ExecutionNoise(scale, seed);
}
