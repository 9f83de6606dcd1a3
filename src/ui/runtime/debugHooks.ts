// Read-only hooks on `window.cascadeDebug` for the browser tests and the benchmark
// (scripts/bench-browser.ts): frames drawn, state, and frame, step and policy-query timings.
import type { FeasibilityReport } from '../../control/feasibilityReport';
import type { JugglerSession } from '../../control/session';
import type { Controller } from './jugglerFactory';
import type { JugglerRunner } from './jugglerRunner';
import type { AppSettings } from './urlState';

function median(times: number[]): number {
  times.sort((a, b) => a - b);
  return times[Math.floor(times.length / 2)];
}

/** Frames drawn and the scene shown: what both pages offer. */
export function runnerHooks(runner: JugglerRunner) {
  return {
    frames: () => runner.frames,
    snapshot: () => {
      const s = runner.getSession()?.snapshot();
      return s ? { timeS: s.timeS, ballCount: s.ballCount, balls: Array.from(s.balls) } : null;
    },
  };
}

export interface AppDebugSources {
  runner: JugglerRunner;
  settings: AppSettings;
  session: () => JugglerSession | null;
  controller: () => Controller;
  /** The difficulty panel's last finished report (difficultyPanel.ts). */
  difficulty: () => FeasibilityReport | null;
}

export function installDebugHooks(hooks: object): void {
  (globalThis as { cascadeDebug?: unknown }).cascadeDebug = hooks;
}

/** The app's hooks: the runner's, plus stats, settings, the controller and timings. */
export function appHooks({
  runner,
  settings,
  session,
  controller,
  difficulty,
}: AppDebugSources): object {
  return {
    ...runnerHooks(runner),
    frameWorkMs: () => [...runner.frameWorkMs],
    stepMs: () => [...runner.stepMs],
    renderMs: () => [...runner.renderMs],
    stats: () => runner.getSession()?.stats() ?? null,
    settings: () => ({ ...settings }),
    controller: () => controller().kind,
    difficulty: () => difficulty(),
    /** Median ms of `n` session steps run back to back while the animation is paused. */
    timeSteps: async (n: number) => {
      const s = session();
      if (!s) return null;
      const wasPaused = runner.isPaused();
      runner.setPaused(true);
      const times: number[] = [];
      for (let i = 0; i < n; i++) {
        const t = performance.now();
        await s.step();
        times.push(performance.now() - t);
      }
      runner.setPaused(wasPaused);
      return median(times);
    },
    /** Median ms of one step's worst-case policy work: catch and throw, both arms (batch 2). */
    timePolicyQueries: async (n: number) => {
      const { policies } = controller();
      const catchObs = new Float32Array(2 * policies.catch.obsSize);
      const throwObs = new Float32Array(2 * policies.throw.obsSize);
      const times: number[] = [];
      for (let i = 0; i < n; i++) {
        const t = performance.now();
        await policies.catch.act(catchObs, 2);
        await policies.throw.act(throwObs, 2);
        times.push(performance.now() - t);
      }
      return median(times);
    },
  };
}
