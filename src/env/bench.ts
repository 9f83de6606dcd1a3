// Speed benchmark of the envs: one CatchEnv / ThrowEnv step (one arm, one ball, observation and
// reward included), medians over chunks; the env server adds its protocol on top of this.
import { clock, quantile } from '../sim/bench';
import { mulberry32 } from '../sim/random';
import { CatchEnv } from './catchEnv';
import { ThrowEnv } from './throwEnv';

export interface EnvBench {
  catchEnvStepMicros: number;
  throwEnvStepMicros: number;
  samples: number;
}

function envStepMicros(env: CatchEnv | ThrowEnv, chunks: number, stepsPerChunk: number): number {
  const rng = mulberry32(1);
  const out: number[] = [];
  const a = new Float32Array(3);
  env.reset({ seed: 1 });
  for (let c = 0; c < chunks + 5; c++) {
    const t0 = clock.now();
    for (let s = 0; s < stepsPerChunk; s++) {
      for (let k = 0; k < 3; k++) a[k] = 0.6 * (rng() - 0.5);
      const r = env.step(a);
      if (r.terminated || r.truncated) env.reset();
    }
    if (c >= 5) out.push(((clock.now() - t0) * 1000) / stepsPerChunk); // after JIT warm-up
  }
  return quantile(out, 0.5);
}

/** Median µs per env step of each env, resets included (about a second of wall time). */
export function benchEnvSteps(chunks = 60, stepsPerChunk = 100): EnvBench {
  return {
    catchEnvStepMicros: envStepMicros(new CatchEnv(), chunks, stepsPerChunk),
    throwEnvStepMicros: envStepMicros(new ThrowEnv(), chunks, stepsPerChunk),
    samples: chunks * stepsPerChunk,
  };
}
