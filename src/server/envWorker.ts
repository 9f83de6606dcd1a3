// One shard of a sharded env server (shardedEnvBatch.ts): creates envs [lo, hi) with the same
// seeds the main thread would, then serves step/reset commands over shared memory until closed.
import { parentPort, workerData } from 'node:worker_threads';
import type { Env } from '../env/types';
import { resetRange, stepRange, type StepBuffers } from './envBatch';
import { lookupEnvKind } from './envRegistry';
import type { EnvInfo } from './protocol';
import {
  CMD_CLOSE,
  CMD_IDLE,
  CMD_RESET,
  CMD_STEP,
  CTRL_CMD,
  CTRL_DONE,
  CTRL_STATUS,
  CTRL_STRIDE,
  CTRL_TEXT_LENGTH,
  STATUS_ERROR,
  SPIN_MS,
  STATUS_OK,
  TEXT_BYTES_PER_WORKER,
  waitWhileEqual,
  type WorkerSetup,
} from './shardedEnvBatch';

async function main(setup: WorkerSetup): Promise<void> {
  const found = await lookupEnvKind(setup.envName);
  if (!found.ok) throw new Error(found.message);
  const envs: Env[] = [];
  for (let i = setup.lo; i < setup.hi; i++)
    envs[i] = found.kind.create(i, setup.seed + i, setup.config);
  const ctrl = new Int32Array(setup.ctrl);
  const text = new Uint8Array(setup.text);
  const buffers: StepBuffers = {
    actions: new Float32Array(setup.actions),
    obs: new Float32Array(setup.obs),
    rewards: new Float32Array(setup.rewards),
    flags: new Uint8Array(setup.flags),
    finalObs: new Float32Array(setup.finalObs),
  };
  const seeds = new Float64Array(setup.seeds);
  const base = setup.slot * CTRL_STRIDE;
  const encoder = new TextEncoder();
  const reply = (status: number, message: string): void => {
    const bytes = encoder.encode(message);
    const length = Math.min(bytes.length, TEXT_BYTES_PER_WORKER);
    text.set(bytes.subarray(0, length), setup.slot * TEXT_BYTES_PER_WORKER);
    Atomics.store(ctrl, base + CTRL_TEXT_LENGTH, length);
    Atomics.store(ctrl, base + CTRL_STATUS, status);
    Atomics.store(ctrl, base + CTRL_CMD, CMD_IDLE);
    Atomics.store(ctrl, base + CTRL_DONE, 1);
    Atomics.notify(ctrl, base + CTRL_DONE);
  };
  parentPort!.postMessage({ ready: true });
  for (;;) {
    waitWhileEqual(ctrl, base + CTRL_CMD, CMD_IDLE, SPIN_MS, Infinity);
    const cmd = Atomics.load(ctrl, base + CTRL_CMD);
    if (cmd === CMD_CLOSE) return;
    try {
      if (cmd === CMD_STEP) {
        const ended: Record<string, EnvInfo> = {};
        stepRange(envs, setup.lo, setup.hi, buffers, ended);
        reply(STATUS_OK, JSON.stringify(ended));
      } else if (cmd === CMD_RESET) {
        reply(STATUS_OK, JSON.stringify(resetRange(envs, setup.lo, setup.hi, seeds, buffers.obs)));
      } else {
        reply(STATUS_ERROR, `env worker ${setup.slot}: unknown command ${cmd}`);
      }
    } catch (err) {
      reply(STATUS_ERROR, `env error: ${err instanceof Error ? err.message : String(err)}`);
    }
  }
}

main(workerData as WorkerSetup).catch((err: unknown) => {
  parentPort!.postMessage({ error: err instanceof Error ? err.message : String(err) });
});
