// The env server as a separate process: spec, reset/step semantics, auto-reset, error replies for
// malformed frames, and the client noticing at once when the server dies.
import { spawnSync } from 'node:child_process';
import { afterEach, describe, expect, it } from 'vitest';
import {
  ENV_SERVER_ENTRY,
  ENV_SERVER_LAUNCHER,
  EnvServerClient,
  EnvServerDied,
  EnvServerError,
} from '../../src/server/envClient';
import {
  encodeFrame,
  encodeStepRequest,
  FLAG_TERMINATED,
  FLAG_TRUNCATED,
  OP_ERROR,
  OP_REFERENCE,
  OP_RESET,
  OP_STEP,
  PROTOCOL_VERSION,
} from '../../src/server/protocol';
import { createReferencePolicies } from '../../src/control/reference';
import { createEnv, currentEnvSpec } from '../../src/env';
import { LocalEnvBatch } from '../../src/server/envBatch';

const clients: EnvServerClient[] = [];
async function start(numEnvs: number, seed = 0): Promise<EnvServerClient> {
  const c = await EnvServerClient.start({ env: 'test-reach', numEnvs, seed });
  clients.push(c);
  return c;
}
afterEach(async () => {
  while (clients.length > 0) await clients.pop()!.close();
});

/** Actions that drive each test-reach hand straight at its target (obs 2, 3 = target offset). */
function towardTarget(obs: Float32Array, n: number): Float32Array {
  const a = new Float32Array(2 * n);
  for (let i = 0; i < n; i++) {
    const dx = obs[4 * i + 2];
    const dy = obs[4 * i + 3];
    const d = Math.hypot(dx, dy) || 1;
    a[2 * i] = dx / d;
    a[2 * i + 1] = dy / d;
  }
  return a;
}

describe('env server', () => {
  it('reports its spec', async () => {
    const c = await start(3);
    const spec = await c.spec();
    expect(spec.protocolVersion).toBe(PROTOCOL_VERSION);
    expect(spec).toMatchObject({ env: 'test-reach', numEnvs: 3, obsSize: 4, actionSize: 2 });
    expect(spec.envSpec.hash).toMatch(/^[0-9a-f]{16}$/);
  });

  it('resets deterministically per seed and steps a batch', async () => {
    const c = await start(4);
    const a = await c.reset([1, 2, 3, 4]);
    const b = await c.reset([1, 2, 3, 4]);
    expect(Array.from(b.obs)).toEqual(Array.from(a.obs));
    expect(a.obs.length).toBe(16);
    const other = await c.reset([9, 2, 3, 4]);
    expect(Array.from(other.obs.subarray(0, 4))).not.toEqual(Array.from(a.obs.subarray(0, 4)));
    expect(Array.from(other.obs.subarray(4))).toEqual(Array.from(a.obs.subarray(4)));
    const r = await c.step(new Float32Array(8));
    expect(r.obs.length).toBe(16);
    expect(r.rewards.length).toBe(4);
    expect(Array.from(r.flags)).toEqual([0, 0, 0, 0]);
  });

  it('auto-resets an env whose episode ended and returns its final observation and info', async () => {
    const c = await start(2);
    let { obs } = await c.reset([5, 6]);
    const ended = new Set<number>();
    for (let t = 0; t < 100 && ended.size < 2; t++) {
      const prev = obs;
      const r = await c.step(towardTarget(obs, 2));
      for (let i = 0; i < 2; i++) {
        if (r.flags[i] !== 0) {
          expect(r.flags[i] & FLAG_TERMINATED).toBe(FLAG_TERMINATED);
          expect(r.finalInfo[String(i)].success).toBe(true);
          // The final observation is near the target; the new one is a fresh episode.
          expect(Math.hypot(r.finalObs[4 * i + 2], r.finalObs[4 * i + 3])).toBeLessThan(0.05);
          expect(r.obs[4 * i]).not.toBe(r.finalObs[4 * i]);
          ended.add(i);
        } else {
          expect(Array.from(r.finalObs.subarray(4 * i, 4 * i + 4))).toEqual([0, 0, 0, 0]);
        }
      }
      obs = r.obs;
      expect(prev).not.toBe(obs);
    }
    expect(ended.size).toBe(2);
  });

  it('truncates at the time limit', async () => {
    const c = await start(1);
    await c.reset([3]);
    let flags = 0;
    for (let t = 0; t < 60; t++) flags = (await c.step(new Float32Array(2))).flags[0];
    expect(flags).toBe(FLAG_TRUNCATED);
  });

  it('answers malformed requests with errors and keeps serving', async () => {
    const c = await start(2);
    await expect(c.request(encodeFrame(99))).rejects.toThrow(/unknown opcode 99/);
    await expect(c.request(encodeFrame(OP_STEP, Buffer.alloc(2)))).rejects.toThrow(
      /body too short/,
    );
    await expect(c.request(encodeStepRequest(new Float32Array(6), 3))).rejects.toThrow(
      /request is for 3 envs, this server hosts 2/,
    );
    const short = encodeStepRequest(new Float32Array(3), 2);
    await expect(c.request(short)).rejects.toThrow(/expected 20/);
    await expect(c.step(Float32Array.of(0, 0, NaN, 0))).rejects.toThrow(/action 0 of env 1 is NaN/);
    const badSeed = Buffer.alloc(4 + 16);
    badSeed.writeUInt32LE(2, 0);
    badSeed.writeDoubleLE(1.5, 4);
    await expect(c.request(encodeFrame(OP_RESET, badSeed))).rejects.toThrow(/seed of env 0 is 1.5/);
    // Still alive and correct after all of that.
    const r = await c.reset([1, 2]);
    expect(r.obs.length).toBe(8);
  });

  it('reports a framing error and exits instead of waiting for a huge body', async () => {
    const c = await start(1);
    const bogus = Buffer.alloc(8);
    bogus.writeUInt32LE(0xffffffff, 0);
    bogus.writeUInt32LE(OP_STEP, 4);
    await expect(c.request(bogus)).rejects.toBeInstanceOf(EnvServerError);
    await expect(c.reset([1])).rejects.toBeInstanceOf(EnvServerDied);
  });

  it('answers a frame cut short by the end of stdin with an error frame and exit 2', () => {
    const cut = Buffer.alloc(8 + 10);
    cut.writeUInt32LE(100, 0);
    cut.writeUInt32LE(OP_STEP, 4);
    const r = spawnSync(process.execPath, [ENV_SERVER_LAUNCHER, '--env', 'test-reach'], {
      input: Buffer.concat([encodeFrame(1), cut]),
      timeout: 30_000,
    });
    expect(r.status).toBe(2);
    // The spec reply, then the error frame.
    const specLength = r.stdout.readUInt32LE(0);
    const error = r.stdout.subarray(8 + specLength);
    expect(error.readUInt32LE(4)).toBe(OP_ERROR);
    expect(error.subarray(8).toString('utf8')).toBe(
      'framing error: stdin closed inside a frame (18 of 108 bytes, opcode 3)',
    );
    expect(error.readUInt32LE(0)).toBe(error.length - 8);
  });

  it('stops reading while its client does not read its replies (back-pressure)', async () => {
    const { spawn } = await import('node:child_process');
    const child = spawn(process.execPath, [ENV_SERVER_LAUNCHER, '--env', 'test-reach'], {
      stdio: ['pipe', 'pipe', 'inherit'],
    });
    try {
      child.stdout.pause();
      // 60 000 spec requests (480 kB) whose replies (tens of MB) nobody reads yet.
      const requests = Buffer.concat(Array.from({ length: 60_000 }, () => encodeFrame(1)));
      child.stdin.write(requests);
      await new Promise((r) => setTimeout(r, 2000));
      // The server stopped taking requests: most of them still wait on this side of the pipe.
      expect(child.stdin.writableLength).toBeGreaterThan(requests.length / 2);
      // Read on: every request gets its reply.
      let replies = 0;
      let pending = Buffer.alloc(0);
      await new Promise<void>((resolve) => {
        child.stdout.on('data', (chunk: Buffer) => {
          pending = Buffer.concat([pending, chunk]);
          while (pending.length >= 8 && pending.length >= 8 + pending.readUInt32LE(0)) {
            pending = pending.subarray(8 + pending.readUInt32LE(0));
            if (++replies === 60_000) resolve();
          }
        });
        child.stdout.resume();
      });
      expect(replies).toBe(60_000);
    } finally {
      child.kill();
    }
  }, 60_000);

  it('lets a waiting client see at once that the server died', async () => {
    const c = await start(1);
    await c.reset([1]);
    const waiting = c.step(new Float32Array(2)).then(() => c.step(new Float32Array(2)));
    c.kill();
    await expect(waiting).rejects.toThrow(/env server exited \(signal SIGKILL\)/);
  });

  it.each([
    ['the bundling launcher', [ENV_SERVER_LAUNCHER]],
    ['the TypeScript entry under tsx', ['--import', 'tsx', ENV_SERVER_ENTRY]],
  ])('exits when its stdin closes (%s)', (_what, entry) => {
    const r = spawnSync(process.execPath, [...entry, '--env', 'test-reach'], {
      input: Buffer.alloc(0),
      timeout: 30_000,
    });
    expect(r.status).toBe(0);
    expect(r.stdout.length).toBe(0);
  });

  it.each([
    [['--env', 'nope'], /unknown env "nope"/],
    [['--env', 'test-reach', '--envs', '0'], /--envs must be a whole number from 1 to 4096, got 0/],
    [
      ['--env', 'test-reach', '--seed', '0x10'],
      /--seed must be a whole number from 0 to \d+, got "0x10"/,
    ],
    [
      ['--env', 'test-reach', '--seed', '1e30'],
      /--seed must be a whole number from 0 to \d+, got 1e30/,
    ],
    [['--env', 'test-reach', '--envs', '2', '--envs', '3'], /--envs is given twice/],
    [['--env', 'test-reach', '--config', '{x'], /--config is not valid JSON/],
    [[], /--env is required/],
    [['--env', 'test-reach', '--workers', '2'], /unknown option --workers \(removed: .*one thread/],
    [
      ['--env', 'catch', '--config', '{"rewards":{"catch":"x"}}'],
      /^env-server: cannot create env "catch": invalid catch env config: rewards\.catch must be a finite number, got "x"\n/,
    ],
    [['--env', 'throw', '--config', '{"reward":{}}'], /invalid throw env config: .*reward/],
  ])('rejects bad arguments %j with a message and exit 2', (args, message) => {
    const r = spawnSync(process.execPath, [ENV_SERVER_LAUNCHER, ...args], {
      input: Buffer.alloc(0),
      timeout: 30_000,
    });
    expect(r.status).toBe(2);
    expect(r.stderr.toString()).toMatch(message);
    expect(r.stderr.toString()).not.toMatch(/at .*\.ts:\d+/);
  });

  it('serves the juggler envs with their spec hash and reference controller labels', async () => {
    const c = await EnvServerClient.start({ env: 'catch', numEnvs: 2, seed: 4 });
    clients.push(c);
    const spec = await c.spec();
    expect(spec.envSpec.hash).toBe(currentEnvSpec().sha256);
    expect(spec.obsSize).toBe(15);
    const { obs } = await c.reset([1, 2]);
    const body = Buffer.alloc(4 + obs.byteLength);
    body.writeUInt32LE(2, 0);
    Buffer.from(obs.buffer).copy(body, 4);
    const reply = await c.request(encodeFrame(OP_REFERENCE, body), OP_REFERENCE);
    const labels = new Float32Array(
      reply.buffer.slice(reply.byteOffset, reply.byteOffset + reply.length),
    );
    const want = createReferencePolicies().catch.actSync(obs, 2);
    expect(Array.from(labels)).toEqual(Array.from(want));
    const r = await c.step(labels);
    expect(r.obs.length).toBe(30);
  });

  it('refuses a reference request with a non-finite observation, as it refuses such actions', async () => {
    const c = await EnvServerClient.start({ env: 'catch', numEnvs: 1, seed: 0 });
    clients.push(c);
    const { obsSize } = await c.spec();
    const body = Buffer.alloc(4 + 4 * 2 * obsSize);
    body.writeUInt32LE(2, 0);
    body.writeFloatLE(Number.NaN, 4 + 4 * (obsSize + 3));
    await expect(c.request(encodeFrame(OP_REFERENCE, body))).rejects.toThrow(
      /^reference: observation 3 of row 1 is NaN$/,
    );
    body.writeFloatLE(0, 4 + 4 * (obsSize + 3));
    const ok = await c.request(encodeFrame(OP_REFERENCE, body));
    expect(ok.length).toBeGreaterThan(0);
  });

  it('says when an env has no reference controller', async () => {
    const c = await start(1);
    const body = Buffer.alloc(4 + 16);
    body.writeUInt32LE(1, 0);
    await expect(c.request(encodeFrame(OP_REFERENCE, body))).rejects.toThrow(
      /env "test-reach" has no reference controller/,
    );
  });

  it('refuses reference requests when started with --no-reference, and says so in its spec', async () => {
    const c = await EnvServerClient.start({ env: 'catch', numEnvs: 1, refuseReference: true });
    clients.push(c);
    expect((await c.spec()).referenceRefused).toBe(true);
    const body = Buffer.alloc(4 + 4 * c.obsSize);
    body.writeUInt32LE(1, 0);
    await expect(c.request(encodeFrame(OP_REFERENCE, body))).rejects.toThrow(
      /refused, this server was started with --no-reference/,
    );
  });

  it('steps (bundled) exactly like the same envs in this process', async () => {
    const n = 4;
    const server = await EnvServerClient.start({ env: 'throw', numEnvs: n, seed: 21 });
    clients.push(server);
    const local = new LocalEnvBatch(
      Array.from({ length: n }, (_, i) => createEnv('throw', { seed: 21 + i })),
    );
    const d = local.obsSize;
    const b = {
      actions: new Float32Array(n * local.actionSize),
      obs: new Float32Array(n * d),
      rewards: new Float32Array(n),
      flags: new Uint8Array(n),
      finalObs: new Float32Array(n * d),
    };
    local.reset(new Float64Array(n).fill(NaN), b.obs);
    expect(Array.from((await server.reset()).obs)).toEqual(Array.from(b.obs));
    let ended = 0;
    for (let t = 0; t < 150; t++) {
      b.actions = Float32Array.from({ length: n * 3 }, (_, k) => Math.cos(0.21 * t + 1.3 * k));
      const r = await server.step(b.actions);
      const info = local.step(b);
      expect(Array.from(r.obs)).toEqual(Array.from(b.obs));
      expect(Array.from(r.rewards)).toEqual(Array.from(b.rewards));
      expect(r.finalInfo).toEqual(JSON.parse(JSON.stringify(info)));
      ended += Object.keys(info).length;
    }
    expect(ended).toBeGreaterThan(4);
  });
});
