// The learned policies from a folder on disk (`policies/` unless told otherwise), for the command
// line and the scripts: Node's fs reads the files, src/control/policyLoader.ts does the rest.
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { loadPolicyPair, type PolicyPairResult } from '../control/policyLoader';

/** "is missing" when there is no such file, else "cannot be read (<the OS's reason>)". */
function unreadable(path: string, e: unknown): string {
  const err = e as NodeJS.ErrnoException;
  return err.code === 'ENOENT' ? `${path} is missing` : `${path} cannot be read (${err.message})`;
}

/** Loads `<dir>/catch.onnx`, `<dir>/throw.onnx` and their `.json`, or says which file is wrong. */
export function loadPolicyFolder(dir: string): Promise<PolicyPairResult> {
  return loadPolicyPair({
    async read(role) {
      const onnxPath = join(dir, `${role}.onnx`);
      const jsonPath = join(dir, `${role}.json`);
      let modelBytes: Uint8Array;
      try {
        modelBytes = new Uint8Array(await readFile(onnxPath));
      } catch (e) {
        throw new Error(`no learned ${role} policy: ${unreadable(onnxPath, e)}`);
      }
      let text: string;
      try {
        text = await readFile(jsonPath, 'utf8');
      } catch (e) {
        throw new Error(`no usable metadata for the ${role} policy: ${unreadable(jsonPath, e)}`);
      }
      try {
        return { modelBytes, metadata: JSON.parse(text) as unknown };
      } catch (e) {
        throw new Error(
          `no usable metadata for the ${role} policy: ${jsonPath}: ${(e as Error).message}`,
        );
      }
    },
    modelName: (role) => join(dir, `${role}.onnx`),
  });
}
