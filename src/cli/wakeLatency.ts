// How long a sleeping thread takes to wake on this machine: the median time from Atomics.notify
// to the woken worker running, after it has slept ~1 ms. On a VM whose idle vCPUs halt, that
// is an exit to the host and back; it varied here from ~70 µs (quiet host) to ~190 µs (busy host)
// with no steal counted, and every env-server message pays it a few times (docs/env-server.md,
// "Speed"). Benchmarks report it beside cpuStealPercent so a slow figure can be read.
import { Worker } from 'node:worker_threads';

const WORKER_CODE = `
const { workerData } = require('node:worker_threads');
const ctrl = new Int32Array(workerData, 0, 2);
const woke = new Float64Array(workerData, 8, 1);
for (;;) {
  Atomics.wait(ctrl, 0, 0);
  woke[0] = performance.timeOrigin + performance.now();
  if (Atomics.load(ctrl, 0) === 2) break;
  Atomics.store(ctrl, 0, 0);
  Atomics.store(ctrl, 1, 1);
  Atomics.notify(ctrl, 1);
}`;

function sleepMs(ms: number): Promise<void> {
  return new Promise((resolve) => setTimeout(resolve, ms));
}

/** Median wake latency of a blocked worker thread, µs, over `samples` wakes. */
export async function measureThreadWakeMicros(samples = 200): Promise<number> {
  const shared = new SharedArrayBuffer(16);
  const ctrl = new Int32Array(shared, 0, 2);
  const woke = new Float64Array(shared, 8, 1);
  const worker = new Worker(WORKER_CODE, { eval: true, workerData: shared });
  try {
    await sleepMs(50);
    const lat: number[] = [];
    for (let i = 0; i < samples + 10; i++) {
      await sleepMs(1);
      Atomics.store(ctrl, 1, 0);
      const sent = performance.timeOrigin + performance.now();
      Atomics.store(ctrl, 0, 1);
      Atomics.notify(ctrl, 0);
      Atomics.wait(ctrl, 1, 0, 1000);
      if (i >= 10) lat.push((woke[0] - sent) * 1000);
    }
    lat.sort((a, b) => a - b);
    return lat[lat.length >> 1];
  } finally {
    Atomics.store(ctrl, 0, 2);
    Atomics.notify(ctrl, 0);
    await worker.terminate();
  }
}
