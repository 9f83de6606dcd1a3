// Speed benchmark of the physics for `npm run -s cli -- bench`: one 10 ms control step of the
// whole scene (two arms, 7 balls). Medians; never used in tests. Env steps: src/env/bench.ts.
import { defaultJugglerDef } from './def';
import { readyPose } from './pose';
import { mulberry32 } from './random';
import { createWorld, type JugglerWorld } from './world';

export interface PhysicsBench {
  /** Median µs of one 10 ms control step of the full scene: two arms, 7 balls (2 held). */
  physicsMicros: number;
  /** 10th percentile of the same chunks: the least disturbed ones on a busy machine. */
  physicsMicrosP10: number;
  /** Simulated seconds per wall second of the full scene's physics alone. */
  physicsRealtimeFactor: number;
  substeps: number;
  samples: number;
}

/** The host's monotonic clock (Node and browsers both have `performance`; the core lib does not). */
export const clock = (globalThis as unknown as { performance: { now(): number } }).performance;

export function quantile(xs: number[], q: number): number {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * s.length))];
}

function median(xs: number[]): number {
  return quantile(xs, 0.5);
}

function sceneWith7Balls(w: JugglerWorld): void {
  const def = w.def;
  const ready = readyPose(def);
  w.reset(ready);
  w.setArmState(1, ready, [0, 0, 0]);
  w.addBallInHand(0);
  w.addBallInHand(1);
  // Five balls in flight, high enough to stay airborne through one timed chunk.
  for (let i = 0; i < 5; i++) w.addBallInFlight(-0.3 + 0.15 * i, 1.2 + 0.3 * i, 0.2, 6 + i);
  w.setCatchMode(0, false);
  w.setCatchMode(1, true);
  w.setWind(0.3);
}

/** Runs the benchmark (under a second of wall time). */
export function benchPhysics(chunks = 60, stepsPerChunk = 100): PhysicsBench {
  const def = defaultJugglerDef();
  const w = createWorld(def, { arms: 'both', ballCapacity: 8 });
  const rng = mulberry32(1);
  const ready = readyPose(def);
  const targets = new Float64Array(3);
  const perStep: number[] = [];
  for (let c = 0; c < chunks + 5; c++) {
    sceneWith7Balls(w);
    const t0 = clock.now();
    for (let s = 0; s < stepsPerChunk; s++) {
      // Juggling-like motion: both arms swing around the ready pose.
      const phase = (s + c) * 0.06;
      for (const arm of [0, 1] as const) {
        targets[0] = ready[0] + 0.3 * Math.sin(phase + arm);
        targets[1] = ready[1] + 0.4 * Math.sin(phase + 1 + arm);
        targets[2] = ready[2] + 0.2 * (rng() - 0.5);
        w.setJointTargets(arm, targets);
      }
      w.step();
      w.drainEvents();
    }
    const us = ((clock.now() - t0) * 1000) / stepsPerChunk;
    if (c >= 5) perStep.push(us); // the first chunks warm the JIT up
  }
  const physicsMicros = median(perStep);
  return {
    physicsMicros,
    physicsMicrosP10: quantile(perStep, 0.1),
    physicsRealtimeFactor: (def.controlDtS * 1e6) / physicsMicros,
    substeps: def.substeps,
    samples: chunks * stepsPerChunk,
  };
}
