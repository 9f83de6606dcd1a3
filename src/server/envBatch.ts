// A batch of envs stepped together in the server's one thread, writing into caller-owned typed
// arrays (the reply's layout).
import type { Env } from '../env/types';
import { FLAG_TERMINATED, FLAG_TRUNCATED, type EnvInfo } from './protocol';

/** Outputs of one batched step, n = numEnvs rows each. */
export interface StepBuffers {
  actions: Float32Array;
  obs: Float32Array;
  rewards: Float32Array;
  flags: Uint8Array;
  finalObs: Float32Array;
}

export interface EnvBatch {
  readonly numEnvs: number;
  readonly obsSize: number;
  readonly actionSize: number;
  /** Resets every env (seed NaN = continue its RNG); writes obs, returns the infos. */
  reset(seeds: Float64Array, obs: Float32Array): EnvInfo[];
  /** Steps every env with auto-reset; returns the end-of-episode infos by env index. */
  step(b: StepBuffers): Record<string, EnvInfo>;
  close(): void;
}

/** Resets envs [lo, hi) of `envs` (indices are global). */
export function resetRange(
  envs: Env[],
  lo: number,
  hi: number,
  seeds: Float64Array,
  obs: Float32Array,
): EnvInfo[] {
  const d = envs[lo]?.obsSize ?? 0;
  const infos: EnvInfo[] = [];
  for (let i = lo; i < hi; i++) {
    const seed = seeds[i];
    const r = envs[i].reset(Number.isNaN(seed) ? {} : { seed });
    obs.set(r.obs, i * d);
    infos.push(r.info);
  }
  return infos;
}

/** Steps envs [lo, hi) with auto-reset, writing rows of `b`; ended episodes' infos into `ended`. */
export function stepRange(
  envs: Env[],
  lo: number,
  hi: number,
  b: StepBuffers,
  ended: Record<string, EnvInfo>,
): void {
  if (hi <= lo) return;
  const d = envs[lo].obsSize;
  const a = envs[lo].actionSize;
  for (let i = lo; i < hi; i++) {
    const r = envs[i].step(b.actions.subarray(i * a, (i + 1) * a));
    b.rewards[i] = r.reward;
    if (r.terminated || r.truncated) {
      b.flags[i] = (r.terminated ? FLAG_TERMINATED : 0) | (r.truncated ? FLAG_TRUNCATED : 0);
      b.finalObs.set(r.obs, i * d);
      ended[String(i)] = r.info;
      // Auto-reset: the env's own RNG continues, so a seeded run stays reproducible.
      b.obs.set(envs[i].reset().obs, i * d);
    } else {
      b.flags[i] = 0;
      b.finalObs.fill(0, i * d, (i + 1) * d);
      b.obs.set(r.obs, i * d);
    }
  }
}

export class LocalEnvBatch implements EnvBatch {
  readonly numEnvs: number;
  readonly obsSize: number;
  readonly actionSize: number;

  constructor(private readonly envs: Env[]) {
    this.numEnvs = envs.length;
    this.obsSize = envs[0].obsSize;
    this.actionSize = envs[0].actionSize;
  }

  reset(seeds: Float64Array, obs: Float32Array): EnvInfo[] {
    return resetRange(this.envs, 0, this.numEnvs, seeds, obs);
  }

  step(b: StepBuffers): Record<string, EnvInfo> {
    const ended: Record<string, EnvInfo> = {};
    stepRange(this.envs, 0, this.numEnvs, b, ended);
    return ended;
  }

  close(): void {}
}
