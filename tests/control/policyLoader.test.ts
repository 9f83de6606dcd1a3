// The shared policy loader (src/control/policyLoader.ts) with files from a test source: what it
// asks of a model, how a refusal is worded, and which role a failure is reported for; and the
// command line's folder reader on a folder that does not exist.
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
});
