// What the juggling commands (`juggle`, `feasibility`) share about their arguments: the
// --controller choice, the policies it needs (with the hint when the learned ones are missing), and
// a session option's problem said in the command's own flag names.
import { loadReferencePolicies, type PolicyPairResult } from '../control/policyLoader';
import { UsageError } from '../args/args';
import { loadPolicyFolder } from './policyFolder';

export type ControllerName = 'learned' | 'reference';

/** The --controller value, or a UsageError. */
export function controllerFlag(value: unknown, usage: string): ControllerName {
  const c = String(value);
  if (c !== 'learned' && c !== 'reference')
    throw new UsageError(`--controller must be learned or reference, got "${c}"`, usage);
  return c;
}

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
