// The one loader of the learned catch and throw policies, shared by the CLI, the server's data
// tools, the page and <cascade-juggler>. The caller says where a role's two files come from (Node's
// fs: src/cli/policyFolder.ts; fetch with progress: src/ui/policyLoader.ts); what is asked of a
// model is decided here: it runs under onnxruntime-web (imported on demand, so it stays out of a
// page's first load) and is refused unless its metadata names this build's env spec, its role and
// the env's sizes. Browser-safe: no Node APIs, no DOM.
import { ACTION_SIZE } from '../env/actions';
import { CATCH_OBS_SIZE, THROW_OBS_SIZE } from '../env/observations';
import { currentEnvSpec } from '../env/spec';
import type { OnnxPolicy, PolicyExpectation } from './onnxPolicy';
import type { Policy, PolicyRole } from './policy';
import { createReferencePolicies } from './reference';

export type PolicyPair = { catch: Policy; throw: Policy };

export type PolicyPairResult = { ok: true; policies: PolicyPair } | { ok: false; message: string };

/** The roles in the order their failures are reported. */
export const POLICY_ROLES: readonly PolicyRole[] = ['catch', 'throw'];

/** What this build asks of a role's model: the env spec it was trained on, its role and sizes. */
export function policyExpectation(
  role: PolicyRole,
  envSpecHash: string = currentEnvSpec().sha256,
): PolicyExpectation {
  return {
    role,
    envSpecHash,
    obsSize: role === 'catch' ? CATCH_OBS_SIZE : THROW_OBS_SIZE,
    actionSize: ACTION_SIZE,
  };
}

export interface LearnedPolicyArgs {
  role: PolicyRole;
  modelBytes: Uint8Array;
  /** The parsed `<role>.json` written at export. */
  metadata: unknown;
  /** Defaults to the hash of the env spec this build runs. */
  envSpecHash?: string;
  /** Where onnxruntime-web finds its wasm files, when not where it looks by default. */
  wasmPaths?: string;
}

/** One learned policy; rejects with PolicyLoadError (onnxPolicy.ts) saying what does not fit. */
export async function createLearnedPolicy(args: LearnedPolicyArgs): Promise<OnnxPolicy> {
  const { OnnxPolicy } = await import('./onnxPolicy');
  return OnnxPolicy.create({
    modelBytes: args.modelBytes,
    metadata: args.metadata,
    expected: policyExpectation(args.role, args.envSpecHash),
    wasmPaths: args.wasmPaths,
  });
}

/** A role's two files as the caller read them. */
export interface PolicyFiles {
  metadata: unknown;
  modelBytes: Uint8Array;
}

/** Where the learned policies come from. */
export interface PolicySource {
  /** Reads `<role>.json` (parsed) and `<role>.onnx`; rejects with a message naming the file. */
  read(role: PolicyRole): Promise<PolicyFiles>;
  /**
   * The model file's name, when a refused model's message should start with it
   * ("policies/catch.onnx could not be used: ..."); without it the refusal stands alone.
   */
  modelName?(role: PolicyRole): string;
  /** Where onnxruntime-web finds its wasm files, when not where it looks by default. */
  wasmPaths?: string;
}

function errorText(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

/**
 * Both learned policies from `source`, read and loaded side by side. On failure, the message of
 * the first role (catch, then throw) that failed, as soon as that is known.
 */
export async function loadPolicyPair(source: PolicySource): Promise<PolicyPairResult> {
  const envSpecHash = currentEnvSpec().sha256;
  const loading = POLICY_ROLES.map(
    async (role): Promise<{ ok: true; policy: Policy } | { ok: false; message: string }> => {
      let files: PolicyFiles;
      try {
        files = await source.read(role);
      } catch (e) {
        return { ok: false, message: errorText(e) };
      }
      try {
        const policy = await createLearnedPolicy({
          role,
          ...files,
          envSpecHash,
          wasmPaths: source.wasmPaths,
        });
        return { ok: true, policy };
      } catch (e) {
        const name = source.modelName?.(role);
        return {
          ok: false,
          message: name ? `${name} could not be used: ${errorText(e)}` : errorText(e),
        };
      }
    },
  );
  const policies: Partial<PolicyPair> = {};
  for (const [k, role] of POLICY_ROLES.entries()) {
    const r = await loading[k];
    if (!r.ok) return r;
    policies[role] = r.policy;
  }
  return { ok: true, policies: policies as PolicyPair };
}

/** The scripted reference controller (reference.ts) as a pair, in the learned loader's shape. */
export function loadReferencePolicies(): PolicyPairResult {
  return { ok: true, policies: createReferencePolicies() };
}
