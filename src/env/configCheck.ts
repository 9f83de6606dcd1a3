// Checks of an env config (the env server passes the trainer's --config straight to the envs): a
// misspelled key or a non-numeric weight must be refused with its name, not silently ignored.
import { rewardWeightProblems } from './rewards';
import { taskKeyProblems } from './tasks';

/** The keys a catch or throw env config may have (one config shape serves both envs). */
const ENV_CONFIG_KEYS = ['def', 'task', 'rewards', 'maxSteps', 'seed'];

/** Messages for keys of `config` that are not in `known`; empty when all are. */
function configKeyProblems(config: object, known: readonly string[]): string[] {
  return Object.keys(config)
    .filter((k) => !known.includes(k))
    .map((k) => `"${k}" is not an env config key (known: ${known.join(', ')})`);
}

/**
 * Messages for a config's unknown top-level keys, unknown task-distribution fields and bad reward
 * weights (`rewardDefaults`: the env's weights, whose keys are the known ones); empty when usable.
 */
export function envConfigProblems(
  config: { task?: unknown; rewards?: unknown },
  rewardDefaults: object,
): string[] {
  return [
    ...configKeyProblems(config, ENV_CONFIG_KEYS),
    ...taskKeyProblems(config.task),
    ...rewardWeightProblems(config.rewards, rewardDefaults, 'rewards'),
  ];
}
