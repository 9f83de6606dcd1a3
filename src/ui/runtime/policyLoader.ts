// The page's side of loading the learned catch and throw policies: the files come by fetch, the
// .onnx bytes with visible progress, and the shared loader (src/control/policyLoader.ts) checks
// and starts them. Any failure is a message, never a throw, so the app keeps running on the
// reference controller.
import type { PolicyRole } from '../../control/policy';
import { loadPolicyPair, POLICY_ROLES } from '../../control/policyLoader';
import { fetchBytes } from './fetchProgress';
import type { Controller } from './jugglerFactory';

export interface PolicyProgress {
  /** 0..1 over both model files. */
  fraction: number;
  label: string;
}

export type LoadResult = { ok: true; controller: Controller } | { ok: false; message: string };

/**
 * Set by the library build (vite.lib.config.ts) to the folder, relative to the script, holding
 * onnxruntime-web's wasm files; undefined in the app build, which bundles them.
 */
declare const __CASCADE_ORT_WASM_DIR__: string | undefined;

/** Where onnxruntime-web's wasm files are, as an absolute URL (library build), or undefined. */
export function ortWasmPaths(): string | undefined {
  if (typeof __CASCADE_ORT_WASM_DIR__ !== 'string') return undefined;
  return new URL(__CASCADE_ORT_WASM_DIR__, import.meta.url).href;
}

/** Fetch and check `<base><role>.json` (it must be an object); rejects with a message otherwise. */
async function fetchMeta(base: string, role: PolicyRole): Promise<unknown> {
  const url = `${base}${role}.json`;
  const bytes = await fetchBytes(url, () => {});
  let meta: unknown;
  try {
    meta = JSON.parse(new TextDecoder().decode(bytes));
  } catch {
    throw new Error(`${url} is not valid JSON`);
  }
  if (typeof meta !== 'object' || meta === null || Array.isArray(meta))
    throw new Error(`${url} does not describe a policy (expected a JSON object)`);
  return meta;
}

/**
 * Files listed in `<base>manifest.json` (written by the app's Vite plugin), or null when there is
 * no manifest (a folder served some other way): then every file is simply requested.
 */
async function fetchManifest(base: string): Promise<Set<string> | null> {
  try {
    const response = await fetch(`${base}manifest.json`);
    if (!response.ok) return null;
    const body: unknown = await response.json();
    const files = (body as { files?: unknown }).files;
    return Array.isArray(files)
      ? new Set(files.filter((f): f is string => typeof f === 'string'))
      : null;
  } catch {
    return null;
  }
}

/**
 * Load both learned policies from `base` (a URL prefix ending in "/"). Progress is reported over
 * the model bytes; the message on failure names the file and what was wrong with it.
 */
export async function loadLearnedController(
  base: string,
  onProgress: (p: PolicyProgress) => void,
  /** Read `<base>manifest.json` first (true where the app's Vite plugin wrote one). */
  useManifest = true,
  /** onnxruntime-web's wasm folder (a worker passes the page's: its own script lies elsewhere). */
  wasmPaths: string | undefined = ortWasmPaths(),
): Promise<LoadResult> {
  const loaded: Record<PolicyRole, number> = { catch: 0, throw: 0 };
  const total: Record<PolicyRole, number> = { catch: 0, throw: 0 };
  const report = (role: PolicyRole): void => {
    const sumTotal = total.catch + total.throw;
    const sumLoaded = loaded.catch + loaded.throw;
    const fraction = sumTotal > 0 ? sumLoaded / sumTotal : 0;
    onProgress({
      fraction: Math.min(1, fraction),
      label: `${role} policy: ${(loaded[role] / 1024).toFixed(0)} KiB${
        total[role] ? ` of ${(total[role] / 1024).toFixed(0)} KiB` : ''
      }`,
    });
  };
  const manifest = useManifest ? await fetchManifest(base) : null;
  if (manifest) {
    const missing = POLICY_ROLES.flatMap((r) => [`${r}.onnx`, `${r}.json`]).filter(
      (f) => !manifest.has(f),
    );
    if (missing.length > 0)
      return {
        ok: false,
        message: `Learned policies not loaded: ${missing.map((f) => base + f).join(', ')} ${
          missing.length === 1 ? 'is' : 'are'
        } not in this build (train and export them: docs/training.md).`,
      };
  }
  const result = await loadPolicyPair({
    async read(role) {
      const metadata = await fetchMeta(base, role);
      const modelBytes = await fetchBytes(`${base}${role}.onnx`, (l, t) => {
        loaded[role] = l;
        total[role] = t || l;
        report(role);
      });
      return { metadata, modelBytes };
    },
    modelName: (role) => `${base}${role}.onnx`,
    wasmPaths,
  });
  if (!result.ok) return { ok: false, message: `Learned policies not loaded: ${result.message}.` };
  onProgress({ fraction: 1, label: 'policies ready' });
  return { ok: true, controller: { kind: 'learned', policies: result.policies } };
}
