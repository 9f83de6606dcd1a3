// What the juggling commands (`juggle`, `feasibility`, `bench`, `evaluate`) share about their
// arguments: the declarations of --controller and of the session's flags with their ranges, the
// policies a controller needs (with the hint when the learned ones are missing), and a session
// option's problem said in the command's own flag names.
import { loadReferencePolicies, type PolicyPairResult } from '../control/policyLoader';
import { MAX_NOISE_SCALE, USER_DEFAULT_NOISE_SCALE } from '../control/index';
import type { NumberFlag, StringFlag } from '../args/args';
import { loadPolicyFolder } from './policyFolder';

export type ControllerName = 'learned' | 'reference';

export const CONTROLLERS: readonly ControllerName[] = ['learned', 'reference'];

/** `--controller learned|reference` (the parser refuses anything else). */
export const CONTROLLER_FLAG = {
  type: 'string',
  choices: CONTROLLERS,
  default: 'learned',
} as const satisfies StringFlag;

/**
 * The session's flags, with the ranges that checkSessionOptions accepts (tests/cli/args.test.ts
 * holds the two to each other): hand period, dwell ratio, wind.
 */
export const SESSION_FLAGS = {
  period: { type: 'number', min: 0.3, max: 1.2, unit: 's', default: 0.5 },
  dwell: { type: 'number', min: 0.3, max: 0.9, default: 0.7 },
  wind: { type: 'number', min: -20, max: 20, unit: 'm/s²', default: 0 },
} as const satisfies Record<string, NumberFlag>;

/** The execution noise's flags: its scale (1 = human) and its seed (the noise's 32-bit hash). */
export const NOISE_FLAGS = {
  noise: {
    type: 'number',
    min: 0,
    max: MAX_NOISE_SCALE,
    words: `a number from 0 (none) to ${MAX_NOISE_SCALE} (1 = the human default)`,
    default: USER_DEFAULT_NOISE_SCALE,
  },
  seed: { type: 'number', integer: true, min: 0, max: 0xffffffff, default: 0 },
} as const satisfies Record<string, NumberFlag>;

/** The controller's policies: the learned pair from `policiesDir`, or the reference controller. */
export async function controllerPolicies(
  controller: ControllerName,
  policiesDir: string,
): Promise<PolicyPairResult> {
  if (controller === 'reference') return loadReferencePolicies();
  const loaded = await loadPolicyFolder(policiesDir);
  return loaded.ok
    ? loaded
    : {
        ok: false,
        message: `${loaded.message}; train and export them (docs/training.md) or use --controller reference`,
      };
}

/** checkSessionOptions' message with the option names of the command line. */
export function optionProblemAsFlags(message: string): string {
  return message
    .replace('hand period', '--period')
    .replace('dwell ratio', '--dwell')
    .replace('wind', '--wind')
    .replace('noise scale', '--noise')
    .replace(/^seed/, '--seed');
}
