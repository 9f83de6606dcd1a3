// The env server's request handler: owns the N envs and turns one request frame into one reply
// frame (docs/env-server.md). No I/O here, so it can be reasoned about apart from the stdio loop.
import type { EnvBatch } from './envBatch';
import {
  encodeFrame,
  flagsBlockBytes,
  OP_CLOSE,
  OP_ERROR,
  OP_REFERENCE,
  OP_RESET,
  OP_SPEC,
  OP_STEP,
  PROTOCOL_VERSION,
  type ServerSpec,
} from './protocol';

/** A request that cannot be served; the message goes back in an error frame. */
class RequestError extends Error {}

export class EnvServerCore {
  readonly obsSize: number;
  readonly actionSize: number;
  readonly numEnvs: number;
  private readonly obsBuffer: Float32Array;

  constructor(
    readonly envName: string,
    readonly batch: EnvBatch,
    readonly envSpec: Record<string, unknown>,
    private readonly referenceActions?: (obs: Float32Array, batch: number) => Float32Array,
    /** Refuse reference-action requests (`--no-reference`): an RL run must learn without them. */
    private readonly refuseReference = false,
  ) {
    this.numEnvs = batch.numEnvs;
    this.obsSize = batch.obsSize;
    this.actionSize = batch.actionSize;
    this.obsBuffer = new Float32Array(this.numEnvs * this.obsSize);
  }

  /** Answers one request frame body; returns the reply frame. Never throws on bad input. */
  handle(op: number, body: Buffer): { reply: Buffer; close: boolean } {
    try {
      switch (op) {
        case OP_SPEC:
          return { reply: this.spec(body), close: false };
        case OP_RESET:
          return { reply: this.reset(body), close: false };
        case OP_STEP:
          return { reply: this.step(body), close: false };
        case OP_CLOSE:
          return { reply: encodeFrame(OP_CLOSE), close: true };
        case OP_REFERENCE:
          return { reply: this.reference(body), close: false };
        default:
          throw new RequestError(
            `unknown opcode ${op} (expected ${OP_SPEC} spec, ${OP_RESET} reset, ${OP_STEP} step, ${OP_CLOSE} close)`,
          );
      }
    } catch (err) {
      const message =
        err instanceof RequestError
          ? err.message
          : `env error: ${err instanceof Error ? err.message : String(err)}`;
      return { reply: encodeFrame(OP_ERROR, Buffer.from(message, 'utf8')), close: false };
    }
  }

  private spec(body: Buffer): Buffer {
    if (body.length !== 0)
      throw new RequestError(`spec: body must be empty, got ${body.length} bytes`);
    const spec: ServerSpec = {
      protocolVersion: PROTOCOL_VERSION,
      env: this.envName,
      numEnvs: this.numEnvs,
      obsSize: this.obsSize,
      actionSize: this.actionSize,
      autoReset: true,
      envSpec: this.envSpec,
      referenceRefused: this.refuseReference,
    };
    return encodeFrame(OP_SPEC, Buffer.from(JSON.stringify(spec), 'utf8'));
  }

  private checkCount(what: string, body: Buffer, bytesPerEnv: number): void {
    const n = this.numEnvs;
    if (body.length < 4) throw new RequestError(`${what}: body too short (${body.length} bytes)`);
    const count = body.readUInt32LE(0);
    if (count !== n)
      throw new RequestError(`${what}: request is for ${count} envs, this server hosts ${n}`);
    const want = 4 + bytesPerEnv * n;
    if (body.length !== want)
      throw new RequestError(
        `${what}: body is ${body.length} bytes, expected ${want} (4 + ${n} envs × ${bytesPerEnv})`,
      );
  }

  private reset(body: Buffer): Buffer {
    this.checkCount('reset', body, 8);
    const seeds = new Float64Array(this.numEnvs);
    for (let i = 0; i < this.numEnvs; i++) {
      const seed = body.readDoubleLE(4 + 8 * i);
      if (!Number.isNaN(seed) && !Number.isInteger(seed))
        throw new RequestError(`reset: seed of env ${i} is ${seed}, not an integer or NaN`);
      seeds[i] = seed;
    }
    const infos = this.batch.reset(seeds, this.obsBuffer);
    const json = Buffer.from(JSON.stringify(infos), 'utf8');
    const obsBytes = this.obsBuffer.byteLength;
    const out = Buffer.allocUnsafe(obsBytes + 4 + json.length);
    out.set(new Uint8Array(this.obsBuffer.buffer), 0);
    out.writeUInt32LE(json.length, obsBytes);
    out.set(json, obsBytes + 4);
    return encodeFrame(OP_RESET, out);
  }

  private reference(body: Buffer): Buffer {
    if (this.refuseReference)
      throw new RequestError(
        'reference: refused, this server was started with --no-reference (reinforcement learning from the reward alone)',
      );
    if (!this.referenceActions)
      throw new RequestError(`reference: env "${this.envName}" has no reference controller`);
    if (body.length < 4) throw new RequestError(`reference: body too short (${body.length} bytes)`);
    const batch = body.readUInt32LE(0);
    const want = 4 + 4 * batch * this.obsSize;
    if (body.length !== want)
      throw new RequestError(
        `reference: body is ${body.length} bytes, expected ${want} (4 + ${batch} × ${this.obsSize} floats)`,
      );
    const obs = new Float32Array(batch * this.obsSize);
    new Uint8Array(obs.buffer).set(body.subarray(4));
    // Refused like a non-finite action: labels computed from NaN would be NaN.
    for (let k = 0; k < obs.length; k++)
      if (!Number.isFinite(obs[k]))
        throw new RequestError(
          `reference: observation ${k % this.obsSize} of row ${Math.floor(k / this.obsSize)} is ${obs[k]}`,
        );
    const actions = this.referenceActions(obs, batch);
    return encodeFrame(
      OP_REFERENCE,
      new Uint8Array(actions.buffer, actions.byteOffset, 4 * batch * this.actionSize),
    );
  }

  private step(body: Buffer): Buffer {
    const n = this.numEnvs;
    const { obsSize, actionSize } = this;
    this.checkCount('step', body, 4 * actionSize);
    // Copy into an aligned array: the body's offset inside Node's pooled buffer is arbitrary.
    const actions = new Float32Array(n * actionSize);
    new Uint8Array(actions.buffer).set(body.subarray(4));
    for (let k = 0; k < actions.length; k++) {
      if (!Number.isFinite(actions[k]))
        throw new RequestError(
          `step: action ${k % actionSize} of env ${Math.floor(k / actionSize)} is ${actions[k]}`,
        );
    }
    const flagsBytes = flagsBlockBytes(n);
    const obsBytes = 4 * n * obsSize;
    const fixedBytes = obsBytes + 4 * n + flagsBytes + obsBytes;
    const fixed = new ArrayBuffer(fixedBytes);
    const obs = new Float32Array(fixed, 0, n * obsSize);
    const rewards = new Float32Array(fixed, obsBytes, n);
    const flags = new Uint8Array(fixed, obsBytes + 4 * n, n);
    const finalObs = new Float32Array(fixed, obsBytes + 4 * n + flagsBytes, n * obsSize);
    const finalInfo = this.batch.step({ actions, obs, rewards, flags, finalObs });
    const anyDone = Object.keys(finalInfo).length > 0;
    const json = Buffer.from(anyDone ? JSON.stringify(finalInfo) : '{}', 'utf8');
    const out = Buffer.allocUnsafe(fixedBytes + 4 + json.length);
    out.set(new Uint8Array(fixed), 0);
    out.writeUInt32LE(json.length, fixedBytes);
    out.set(json, fixedBytes + 4);
    return encodeFrame(OP_STEP, out);
  }
}
