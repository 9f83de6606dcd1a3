// Parity and loading of exported ONNX actors under onnxruntime-web (Node, wasm): the golden
// observation vectors written at export give the torch actions within 1e-5, and a model whose
// env spec hash does not match is refused with a message.
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { OnnxPolicy, PolicyLoadError, type PolicyMetadata } from '../../src/control/onnxPolicy';
import type { PolicyRole } from '../../src/control/policy';

interface Golden {
  tolerance: number;
  obsSize: number;
  actionSize: number;
  obs: number[][];
  action: number[][];
}

const FIXTURES = join(__dirname, 'fixtures');
const POLICIES = join(__dirname, '..', '..', 'policies');

/** Every exported model with golden vectors: the test fixture and the shipped policies. */
function exportedModels(): { dir: string; name: string }[] {
  const found = [{ dir: FIXTURES, name: 'test-reach' }];
  if (existsSync(POLICIES))
    for (const f of readdirSync(POLICIES))
      if (f.endsWith('.golden.json'))
        found.push({ dir: POLICIES, name: f.replace('.golden.json', '') });
  return found;
}

function load(dir: string, name: string) {
  const metadata = JSON.parse(readFileSync(join(dir, `${name}.json`), 'utf8')) as PolicyMetadata;
  // The test env's actor stands in for a catch policy (the loader checks the metadata's role).
  if (metadata.role === 'test-reach') metadata.role = 'catch';
  const golden = JSON.parse(readFileSync(join(dir, `${name}.golden.json`), 'utf8')) as Golden;
  const modelBytes = new Uint8Array(readFileSync(join(dir, `${name}.onnx`)));
  return { metadata, golden, modelBytes };
}

function expectationFor(metadata: PolicyMetadata) {
  return {
    role: (metadata.name === 'throw' ? 'throw' : 'catch') as PolicyRole,
    envSpecHash: metadata.envSpecHash,
    obsSize: metadata.observation.names.length,
    actionSize: metadata.action.names.length,
  };
}

describe.each(exportedModels())('exported policy $name', ({ dir, name }) => {
  it('matches the torch actions on the golden vectors within the tolerance', async () => {
    const { metadata, golden, modelBytes } = load(dir, name);
    expect(golden.tolerance).toBeLessThanOrEqual(1e-5);
    const policy = await OnnxPolicy.create({
      modelBytes,
      metadata,
      expected: expectationFor(metadata),
    });
    const batch = golden.obs.length;
    const actions = await policy.act(Float32Array.from(golden.obs.flat()), batch);
    const want = golden.action.flat();
    expect(actions.length).toBe(want.length);
    let maxDiff = 0;
    for (let k = 0; k < want.length; k++)
      maxDiff = Math.max(maxDiff, Math.abs(actions[k] - want[k]));
    expect(maxDiff).toBeLessThanOrEqual(golden.tolerance);
    // One row at a time gives the same answer as the batch.
    const one = await policy.act(Float32Array.from(golden.obs[1]), 1);
    expect(Array.from(one)).toEqual(
      Array.from(actions.subarray(golden.actionSize, 2 * golden.actionSize)),
    );
    await policy.dispose();
  });
});

describe('OnnxPolicy refuses what does not fit', () => {
  const { metadata, modelBytes } = load(FIXTURES, 'test-reach');
  const expected = expectationFor(metadata);

  it('a model trained on another env spec', async () => {
    await expect(
      OnnxPolicy.create({
        modelBytes,
        metadata,
        expected: { ...expected, envSpecHash: 'f00dfeedf00dfeed' },
      }),
    ).rejects.toThrow(/trained on env spec [0-9a-f]{16}, this build runs f00dfeedf00dfeed/);
  });

  it('a model with other sizes', async () => {
    await expect(
      OnnxPolicy.create({ modelBytes, metadata, expected: { ...expected, obsSize: 9 } }),
    ).rejects.toThrow(/takes 4 observations/);
  });

  it('metadata written for another role', async () => {
    await expect(
      OnnxPolicy.create({ modelBytes, metadata, expected: { ...expected, role: 'throw' } }),
    ).rejects.toThrow('throw policy: the metadata is for the "catch" role, expected "throw"');
  });

  it('bytes that are not a model', async () => {
    await expect(
      OnnxPolicy.create({ modelBytes: new Uint8Array([1, 2, 3]), metadata, expected }),
    ).rejects.toBeInstanceOf(PolicyLoadError);
  });

  it('a wrongly sized observation batch', async () => {
    const policy = await OnnxPolicy.create({ modelBytes, metadata, expected });
    await expect(policy.act(new Float32Array(7), 2)).rejects.toThrow(
      /7 observation values for batch 2/,
    );
  });
});
