// Env server throughput through the real stdio protocol, from this (client) process:
// env-steps per second with 64 envs a message (issue 3 "Speed": target >= 50,000). The server
// runs its envs on one thread, as training uses it (training/cascade_train/env_server.py).
import { mulberry32, signedUnit } from '../sim/random';
import { EnvServerClient } from './envClient';

export interface EnvServerBenchOptions {
  /** Env to host (default `catch`). */
  env?: string;
  /** Envs per message (default 64). */
  numEnvs?: number;
  /** Messages timed after the warm-up (default 2000). */
  messages?: number;
}

export interface EnvServerBenchResult {
  /** Env-steps per second: `envServerEnvsPerMessage` envs a step message, one server thread. */
  envServerStepsPerSecond: number;
  envServerEnv: string;
  envServerEnvsPerMessage: number;
  envServerMessages: number;
}

/** Random actions in [-1, 1], fixed seed so runs are comparable. */
function randomActions(count: number, seed: number): Float32Array {
  const rng = mulberry32(seed);
  return Float32Array.from({ length: count }, () => signedUnit(rng));
}

export async function benchEnvServer(
  options: EnvServerBenchOptions = {},
): Promise<EnvServerBenchResult> {
  const env = options.env ?? 'catch';
  const numEnvs = options.numEnvs ?? 64;
  const messages = options.messages ?? 2000;
  const client = await EnvServerClient.start({ env, numEnvs, seed: 1 });
  try {
    await client.reset(Array.from({ length: numEnvs }, (_, i) => i));
    // A handful of pre-drawn action batches: generating them is not what is measured.
    const batches = Array.from({ length: 8 }, (_, k) =>
      randomActions(numEnvs * client.actionSize, k + 1),
    );
    const warmup = Math.max(50, Math.floor(messages / 10));
    for (let m = 0; m < warmup; m++) await client.step(batches[m % batches.length]);
    const start = process.hrtime.bigint();
    for (let m = 0; m < messages; m++) await client.step(batches[m % batches.length]);
    const seconds = Number(process.hrtime.bigint() - start) / 1e9;
    return {
      envServerStepsPerSecond: Math.round((messages * numEnvs) / seconds),
      envServerEnv: env,
      envServerEnvsPerMessage: numEnvs,
      envServerMessages: messages,
    };
  } finally {
    await client.close();
  }
}
