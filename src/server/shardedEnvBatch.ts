// Envs split across worker threads (`env-server --workers W`): shard 0 runs on the main thread,
// shards 1..W-1 each in a worker; all share the step buffers (SharedArrayBuffer) and meet on
// Atomics, so one batched step costs the slowest shard, not the sum. Same seeds, same results.
import { Worker } from 'node:worker_threads';
import type { Env } from '../env/types';
import { resetRange, stepRange, type EnvBatch, type StepBuffers } from './envBatch';
import type { EnvInfo } from './protocol';

/** Control words per worker in the shared Int32Array. */
const CTRL_STRIDE = 4;
const CTRL_CMD = 0;
const CTRL_DONE = 1;
const CTRL_STATUS = 2;
const CTRL_TEXT_LENGTH = 3;
export const CMD_IDLE = 0;
export const CMD_STEP = 1;
export const CMD_RESET = 2;
export const CMD_CLOSE = 3;
export const STATUS_OK = 0;
export const STATUS_ERROR = 1;
/** Bytes of JSON (infos or an error message) a worker can hand back per request. */
export const TEXT_BYTES_PER_WORKER = 1 << 20;
/** Set (by esbuild's define) when this runs as the bundle of scripts/env-server.mjs. */
declare const __CASCADE_BUNDLED__: boolean | undefined;
const BUNDLED = typeof __CASCADE_BUNDLED__ !== 'undefined' && __CASCADE_BUNDLED__;
/** The worker's code: the bundle beside this one, or the TypeScript source under tsx. */
const WORKER_URL = new URL(BUNDLED ? './envWorker.mjs' : './envWorker.ts', import.meta.url).href;
/** A worker that has not answered after this long is reported, not waited on forever. */
const WORKER_TIMEOUT_MS = 60_000;
/**
 * How long a waiting thread polls before it blocks. A blocked thread here takes 70-190 µs to
 * wake (measured: the VM's idle vCPU is halted; bench's threadWakeMicros), the cost of ~4-10
 * env steps.
 * The main thread polls for its workers' answers; a worker polls for its next command, so a
 * client that steps at once finds it awake. Docs: env-server.md, "Threads".
 */
export const SPIN_MS = 1;

/**
 * Waits while `ctrl[index] === value`: polls for up to `spinMs`, then blocks on Atomics.wait for
 * the rest of `timeoutMs`. Returns false if the value did not change in time.
 */
export function waitWhileEqual(
  ctrl: Int32Array,
  index: number,
  value: number,
  spinMs: number,
  timeoutMs: number,
): boolean {
  if (Atomics.load(ctrl, index) !== value) return true;
  const start = performance.now();
  let now = start;
  while (now - start < spinMs) {
    for (let k = 0; k < 64; k++) if (Atomics.load(ctrl, index) !== value) return true;
    now = performance.now();
  }
  const left = Math.max(0, timeoutMs - (now - start));
  return (
    Atomics.wait(ctrl, index, value, left) !== 'timed-out' || Atomics.load(ctrl, index) !== value
  );
}

/** What each worker gets at start (all buffers shared). */
export interface WorkerSetup {
  envName: string;
  config: Record<string, unknown>;
  seed: number;
  lo: number;
  hi: number;
  slot: number;
  ctrl: SharedArrayBuffer;
  text: SharedArrayBuffer;
  actions: SharedArrayBuffer;
  obs: SharedArrayBuffer;
  rewards: SharedArrayBuffer;
  flags: SharedArrayBuffer;
  finalObs: SharedArrayBuffer;
  seeds: SharedArrayBuffer;
}

/** Shard s of n envs over w shards: [lo, hi). */
export function shardRange(n: number, w: number, s: number): [number, number] {
  const per = Math.ceil(n / w);
  return [Math.min(n, s * per), Math.min(n, (s + 1) * per)];
}

export class ShardedEnvBatch implements EnvBatch {
  readonly numEnvs: number;
  private readonly ctrl: Int32Array;
  private readonly text: Uint8Array;
  private readonly shared: StepBuffers;
  private readonly seeds: Float64Array;
  private readonly localHi: number;

  private constructor(
    private readonly localEnvs: Env[],
    private readonly workers: Worker[],
    setup: Omit<WorkerSetup, 'lo' | 'hi' | 'slot'>,
    readonly obsSize: number,
    readonly actionSize: number,
    numEnvs: number,
  ) {
    this.numEnvs = numEnvs;
    this.ctrl = new Int32Array(setup.ctrl);
    this.text = new Uint8Array(setup.text);
    this.shared = {
      actions: new Float32Array(setup.actions),
      obs: new Float32Array(setup.obs),
      rewards: new Float32Array(setup.rewards),
      flags: new Uint8Array(setup.flags),
      finalObs: new Float32Array(setup.finalObs),
    };
    this.seeds = new Float64Array(setup.seeds);
    this.localHi = localEnvs.length;
  }

  /** Starts `workers - 1` worker threads; `createLocal(i)` makes the main thread's envs. */
  static async start(options: {
    envName: string;
    config: Record<string, unknown>;
    seed: number;
    numEnvs: number;
    workers: number;
    createLocal: (index: number) => Env;
  }): Promise<ShardedEnvBatch> {
    const { numEnvs: n, workers: w } = options;
    const [, localHi] = shardRange(n, w, 0);
    const localEnvs = Array.from({ length: localHi }, (_, i) => options.createLocal(i));
    const d = localEnvs[0].obsSize;
    const a = localEnvs[0].actionSize;
    const setup = {
      envName: options.envName,
      config: options.config,
      seed: options.seed,
      ctrl: new SharedArrayBuffer(4 * CTRL_STRIDE * w),
      text: new SharedArrayBuffer(TEXT_BYTES_PER_WORKER * w),
      actions: new SharedArrayBuffer(4 * n * a),
      obs: new SharedArrayBuffer(4 * n * d),
      rewards: new SharedArrayBuffer(4 * n),
      flags: new SharedArrayBuffer(Math.ceil(n / 4) * 4),
      finalObs: new SharedArrayBuffer(4 * n * d),
      seeds: new SharedArrayBuffer(8 * n),
    };
    const workers: Worker[] = [];
    const ready: Promise<void>[] = [];
    for (let s = 1; s < w; s++) {
      const [lo, hi] = shardRange(n, w, s);
      // Unbundled, the worker is TypeScript: register tsx's loader in it first (workers do not
      // inherit it).
      const bootstrap = BUNDLED
        ? `import(${JSON.stringify(WORKER_URL)})`
        : `import('tsx/esm/api').then((api) => { api.register(); return import(${JSON.stringify(WORKER_URL)}); })`;
      const worker = new Worker(bootstrap, {
        eval: true,
        workerData: { ...setup, lo, hi, slot: s } satisfies WorkerSetup,
      });
      workers.push(worker);
      ready.push(
        new Promise((resolve, reject) => {
          worker.once('message', (m: { ready?: boolean; error?: string }) =>
            m.ready ? resolve() : reject(new Error(m.error ?? 'worker failed to start')),
          );
          worker.once('error', reject);
        }),
      );
    }
    try {
      await Promise.all(ready);
    } catch (err) {
      for (const worker of workers) void worker.terminate();
      throw err;
    }
    return new ShardedEnvBatch(localEnvs, workers, setup, d, a, n);
  }

  /** Tells every worker `cmd`, runs the local shard, then waits for all and collects their text. */
  private roundTrip(cmd: number, local: () => void): string[] {
    for (let s = 1; s <= this.workers.length; s++) {
      const base = s * CTRL_STRIDE;
      Atomics.store(this.ctrl, base + CTRL_DONE, 0);
      Atomics.store(this.ctrl, base + CTRL_CMD, cmd);
      Atomics.notify(this.ctrl, base + CTRL_CMD);
    }
    let localError: unknown = null;
    try {
      local();
    } catch (err) {
      localError = err;
    }
    const texts: string[] = [];
    const errors: string[] = [];
    for (let s = 1; s <= this.workers.length; s++) {
      const base = s * CTRL_STRIDE;
      if (!waitWhileEqual(this.ctrl, base + CTRL_DONE, 0, SPIN_MS, WORKER_TIMEOUT_MS))
        throw new Error(`env worker ${s} did not answer within ${WORKER_TIMEOUT_MS} ms`);
      const length = Atomics.load(this.ctrl, base + CTRL_TEXT_LENGTH);
      const start = s * TEXT_BYTES_PER_WORKER;
      const text = Buffer.from(this.text.slice(start, start + length)).toString('utf8');
      if (Atomics.load(this.ctrl, base + CTRL_STATUS) === STATUS_ERROR) errors.push(text);
      else texts.push(text);
    }
    if (localError) throw localError;
    if (errors.length > 0) throw new Error(errors.join('; '));
    return texts;
  }

  reset(seeds: Float64Array, obs: Float32Array): EnvInfo[] {
    this.seeds.set(seeds);
    let infos: EnvInfo[] = [];
    const texts = this.roundTrip(CMD_RESET, () => {
      infos = resetRange(this.localEnvs, 0, this.localHi, this.seeds, this.shared.obs);
    });
    for (const t of texts) infos.push(...(JSON.parse(t) as EnvInfo[]));
    obs.set(this.shared.obs);
    return infos;
  }

  step(b: StepBuffers): Record<string, EnvInfo> {
    this.shared.actions.set(b.actions);
    const ended: Record<string, EnvInfo> = {};
    const texts = this.roundTrip(CMD_STEP, () =>
      stepRange(this.localEnvs, 0, this.localHi, this.shared, ended),
    );
    for (const t of texts) if (t !== '{}') Object.assign(ended, JSON.parse(t));
    b.obs.set(this.shared.obs);
    b.rewards.set(this.shared.rewards);
    b.flags.set(this.shared.flags.subarray(0, this.numEnvs));
    b.finalObs.set(this.shared.finalObs);
    return ended;
  }

  close(): void {
    for (let s = 1; s <= this.workers.length; s++) {
      Atomics.store(this.ctrl, s * CTRL_STRIDE + CTRL_CMD, CMD_CLOSE);
      Atomics.notify(this.ctrl, s * CTRL_STRIDE + CTRL_CMD);
    }
    for (const worker of this.workers) void worker.terminate();
  }
}

export { CTRL_CMD, CTRL_DONE, CTRL_STATUS, CTRL_STRIDE, CTRL_TEXT_LENGTH };
