// Public API of the RL layer (src/env): the catch and throw envs, the observation builders and
// action mapping the director shares with them, task distributions, rewards and the env spec.
import { CatchEnv, type CatchEnvConfig } from './catchEnv';
import { ThrowEnv, type ThrowEnvConfig } from './throwEnv';
import type { Env } from './types';

export type { Env, EnvResetOptions, EnvStepResult, SpaceSpec } from './types';
/** The envs (Gymnasium-shaped; header docs in each file). */
export { CatchEnv, CATCH_ENV_VERSION, type CatchEnvConfig } from './catchEnv';
export { ThrowEnv, THROW_ENV_VERSION, type ThrowEnvConfig } from './throwEnv';
/**
 * Observation builders over (world, arm, ball, task): use these in the two-arm scene so the
 * policies see exactly what they trained on. Arm frame, left arm mirrored.
 */
export {
  buildCatchObservation,
  buildThrowObservation,
  catchObservationSpace,
  throwObservationSpace,
  CATCH_OBS_SIZE,
  THROW_OBS_SIZE,
} from './observations';
/** The one action mapping: [-1, 1] → anatomical joint targets (and back). */
export { applyAction, actionToTargets, targetsToAction, actionSpace, ACTION_SIZE } from './actions';
/** Arm-frame conversions (shoulder-relative, x medial). */
export { medialSign, worldPointToArm, armPointToWorld, worldXToArm } from './frames';
/** Catching-line crossing of a free ball. */
export { descendingCrossing } from './intercept';
/** Episode distributions. */
export {
  defaultTaskDistribution,
  sampleCatchTask,
  sampleThrowTask,
  armPointInWorld,
  type TaskDistribution,
  type CatchTask,
  type ThrowTask,
} from './tasks';
/** Reward weights (thesis Table 1 defaults) and the effort term. */
export {
  defaultCatchRewardWeights,
  defaultThrowRewardWeights,
  effortCost,
  type CatchRewardWeights,
  type ThrowRewardWeights,
} from './rewards';
/** The env spec committed at policies/env-spec.json. */
export { currentEnvSpec, envSpecText, type EnvSpec, type EnvSpecEntry } from './spec';
export { sha256Hex } from './sha256';
/** Env-step speed benchmark (medians, µs). */
export { benchEnvSteps, type EnvBench } from './bench';

export type EnvName = 'catch' | 'throw';
export type EnvConfig = CatchEnvConfig & ThrowEnvConfig;

/** Creates a catch or throw env; throws an Error with a clear message for an unknown name. */
export function createEnv(name: EnvName, config: EnvConfig = {}): Env {
  if (name === 'catch') return new CatchEnv(config);
  if (name === 'throw') return new ThrowEnv(config);
  throw new Error(`unknown env "${String(name)}" (known: catch, throw)`);
}
