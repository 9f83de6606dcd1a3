// The shared policy loader (src/control/policyLoader.ts) with files from a test source: what it
// asks of a model (its metadata and its graph), how a refusal is worded, and which role a failure
// is reported for; and the command line's folder reader on missing, unreadable and mixed-up files.
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { loadPolicyFolder } from '../../src/cli/policyFolder';
import type { PolicyRole } from '../../src/control/policy';
import {
  loadPolicyPair,
  loadReferencePolicies,
  policyExpectation,
  type PolicyFiles,
  type PolicySource,
} from '../../src/control/policyLoader';
import { ACTION_SIZE } from '../../src/env/actions';
import { CATCH_OBS_SIZE, THROW_OBS_SIZE } from '../../src/env/observations';
import { currentEnvSpec } from '../../src/env/spec';
import { fixtureMetadata, linearTanhModel } from '../browser/onnxFixture';

function files(role: PolicyRole, envSpecHash = currentEnvSpec().sha256): PolicyFiles {
  const obsSize = role === 'catch' ? CATCH_OBS_SIZE : THROW_OBS_SIZE;
  return {
    metadata: fixtureMetadata(role, envSpecHash),
    modelBytes: linearTanhModel(obsSize, ACTION_SIZE, role === 'catch' ? 1 : 2),
  };
}

function source(read: (role: PolicyRole) => Promise<PolicyFiles>, named = false): PolicySource {
  return named ? { read, modelName: (role) => `here/${role}.onnx` } : { read };
}

describe('loadPolicyPair', () => {
  it('asks for this build’s env spec and the env’s sizes', () => {
    expect(policyExpectation('throw')).toEqual({
      role: 'throw',
      envSpecHash: currentEnvSpec().sha256,
      obsSize: THROW_OBS_SIZE,
      actionSize: ACTION_SIZE,
    });
  });

  it('loads a pair that fits and runs it', async () => {
    const r = await loadPolicyPair(source(async (role) => files(role)));
    if (!r.ok) throw new Error(r.message);
    expect(r.policies.catch.role).toBe('catch');
    expect(r.policies.throw.name).toBe('learned:throw');
    const actions = await r.policies.throw.act(new Float32Array(THROW_OBS_SIZE), 1);
    expect(actions.length).toBe(ACTION_SIZE);
  });

  it('refuses a model trained on another env spec, naming the file when the source does', async () => {
    const stale = async (role: PolicyRole) => files(role, 'f00d');
    const plain = await loadPolicyPair(source(stale));
    expect(plain).toEqual({
      ok: false,
      message: expect.stringMatching(/^catch policy: the model was trained on env spec f00d/),
    });
    const named = await loadPolicyPair(source(stale, true));
    expect(named.ok).toBe(false);
    if (!named.ok)
      expect(named.message).toMatch(/^here\/catch\.onnx could not be used: catch policy: /);
  });

  it('refuses a throw model served as the catch model, naming the file and both shapes', async () => {
    // The metadata is the catch policy's, so only the graph itself shows the mix-up.
    const swapped = async (role: PolicyRole): Promise<PolicyFiles> =>
      role === 'catch' ? { ...files('catch'), modelBytes: files('throw').modelBytes } : files(role);
    expect(await loadPolicyPair(source(swapped, true))).toEqual({
      ok: false,
      message:
        `here/catch.onnx could not be used: catch policy: the model's input obs is ` +
        `[batch, ${THROW_OBS_SIZE}] and its output action [batch, ${ACTION_SIZE}]; the catch env ` +
        `needs [batch, ${CATCH_OBS_SIZE}] and [batch, ${ACTION_SIZE}]`,
    });
  });

  it('refuses metadata whose role is another one', async () => {
    const wrongRole = async (role: PolicyRole): Promise<PolicyFiles> => {
      const f = files(role);
      return role === 'throw'
        ? { ...f, metadata: { ...(f.metadata as object), role: 'catch' } }
        : f;
    };
    expect(await loadPolicyPair(source(wrongRole, true))).toEqual({
      ok: false,
      message:
        'here/throw.onnx could not be used: throw policy: the metadata is for the "catch" role, ' +
        'expected "throw"',
    });
  });

  it('reports the catch policy’s failure first, even when the throw policy fails sooner', async () => {
    const r = await loadPolicyPair(
      source(async (role) => {
        if (role === 'throw') throw new Error('throw file unreadable');
        await new Promise((ok) => setTimeout(ok, 20));
        throw new Error('catch file unreadable');
      }),
    );
    expect(r).toEqual({ ok: false, message: 'catch file unreadable' });
  });

  it('reports the throw policy’s failure when the catch policy loads', async () => {
    const r = await loadPolicyPair(
      source(async (role) => {
        if (role === 'throw') throw new Error('throw file unreadable');
        return files(role);
      }),
    );
    expect(r).toEqual({ ok: false, message: 'throw file unreadable' });
  });

  it('gives the reference controller in the same shape', () => {
    const r = loadReferencePolicies();
    expect(r.ok && [r.policies.catch.role, r.policies.throw.role]).toEqual(['catch', 'throw']);
  });
});

describe('loadPolicyFolder', () => {
  it('says which file is missing', async () => {
    expect(await loadPolicyFolder('no/such/dir')).toEqual({
      ok: false,
      message: 'no learned catch policy: no/such/dir/catch.onnx is missing',
    });
  });

  it('calls a file that is there but cannot be read unreadable, with the OS’s reason', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'cascade-policies-'));
    try {
      // A folder in the model's place: unreadable as a file whoever runs the test (root too).
      mkdirSync(join(dir, 'catch.onnx'));
      const r = await loadPolicyFolder(dir);
      expect(r.ok).toBe(false);
      if (!r.ok)
        expect(r.message).toMatch(
          new RegExp(`^no learned catch policy: ${dir}/catch\\.onnx cannot be read \\(EISDIR: `),
        );
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });

  it('names the model file when the graph does not fit', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'cascade-policies-'));
    try {
      for (const role of ['catch', 'throw'] as const) {
        writeFileSync(join(dir, `${role}.json`), JSON.stringify(files(role).metadata));
        writeFileSync(
          join(dir, `${role}.onnx`),
          files(role === 'catch' ? 'throw' : role).modelBytes,
        );
      }
      const r = await loadPolicyFolder(dir);
      expect(r.ok).toBe(false);
      if (!r.ok)
        expect(r.message).toMatch(
          new RegExp(`^${dir}/catch\\.onnx could not be used: catch policy: the model's input`),
        );
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
