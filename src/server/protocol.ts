// The env server's binary, batched wire format (docs/env-server.md): frame layout, opcodes, and the
// encoders/decoders shared by the server and the TypeScript client. All numbers little-endian.

/** Bumped whenever a frame layout changes; `spec` replies carry it. */
export const PROTOCOL_VERSION = 1;

/** Every frame starts with this many bytes: u32 body length, u32 opcode. */
export const HEADER_BYTES = 8;

/** A body larger than this is a framing error: the stream cannot be trusted after it. */
export const MAX_BODY_BYTES = 64 * 1024 * 1024;

export const OP_SPEC = 1;
export const OP_RESET = 2;
export const OP_STEP = 3;
export const OP_CLOSE = 4;
/** The scripted reference controller's actions for given observations (imitation labels). */
export const OP_REFERENCE = 5;
/** Reply only: the body is a UTF-8 message saying what was wrong and where. */
export const OP_ERROR = 0xee;

/** Bits of the per-env flag byte in step replies. */
export const FLAG_TERMINATED = 1;
export const FLAG_TRUNCATED = 2;

export type EnvInfo = Record<string, number | boolean | string>;

/** What `spec` returns (JSON body). `envSpec` is the served env's entry (names, bounds, hash...). */
export interface ServerSpec {
  protocolVersion: number;
  env: string;
  numEnvs: number;
  obsSize: number;
  actionSize: number;
  autoReset: true;
  envSpec: Record<string, unknown>;
  /** True when the server refuses reference-action requests (started with --no-reference). */
  referenceRefused: boolean;
}

/** Builds one frame: header then body. */
export function encodeFrame(op: number, body: Uint8Array = new Uint8Array(0)): Buffer {
  const frame = Buffer.allocUnsafe(HEADER_BYTES + body.byteLength);
  frame.writeUInt32LE(body.byteLength, 0);
  frame.writeUInt32LE(op, 4);
  frame.set(body, HEADER_BYTES);
  return frame;
}

/** Reset request body: u32 n, then n f64 seeds (NaN = no seed: the env's RNG continues). */
export function encodeResetRequest(seeds: (number | null)[]): Buffer {
  const body = Buffer.allocUnsafe(4 + 8 * seeds.length);
  body.writeUInt32LE(seeds.length, 0);
  seeds.forEach((s, i) => body.writeDoubleLE(s === null ? NaN : s, 4 + 8 * i));
  return encodeFrame(OP_RESET, body);
}

/** Step request body: u32 n, then n × actionSize f32 actions, row-major. */
export function encodeStepRequest(actions: Float32Array, n: number): Buffer {
  const body = Buffer.allocUnsafe(4 + actions.byteLength);
  body.writeUInt32LE(n, 0);
  body.set(new Uint8Array(actions.buffer, actions.byteOffset, actions.byteLength), 4);
  return encodeFrame(OP_STEP, body);
}

/** Byte length of the flags block: n bytes padded to a multiple of 4 so later floats stay aligned. */
export function flagsBlockBytes(n: number): number {
  return Math.ceil(n / 4) * 4;
}

export interface StepReply {
  /** n × obsSize: the next observation; for an env that just ended, the first of its new episode. */
  obs: Float32Array;
  rewards: Float32Array;
  flags: Uint8Array;
  /** n × obsSize: the last observation of the episode that ended (zeros where none ended). */
  finalObs: Float32Array;
  /** Info of each env whose episode ended this step, keyed by env index. */
  finalInfo: Record<string, EnvInfo>;
}

function copyFloats(body: Buffer, offset: number, count: number): Float32Array {
  const out = new Float32Array(count);
  new Uint8Array(out.buffer).set(body.subarray(offset, offset + 4 * count));
  return out;
}

/** Decodes a step reply body (see docs/env-server.md for the layout). */
export function decodeStepReply(body: Buffer, n: number, obsSize: number): StepReply {
  let o = 0;
  const obs = copyFloats(body, o, n * obsSize);
  o += 4 * n * obsSize;
  const rewards = copyFloats(body, o, n);
  o += 4 * n;
  const flags = Uint8Array.from(body.subarray(o, o + n));
  o += flagsBlockBytes(n);
  const finalObs = copyFloats(body, o, n * obsSize);
  o += 4 * n * obsSize;
  const jsonLength = body.readUInt32LE(o);
  o += 4;
  const finalInfo = JSON.parse(body.subarray(o, o + jsonLength).toString('utf8')) as Record<
    string,
    EnvInfo
  >;
  return { obs, rewards, flags, finalObs, finalInfo };
}

/** Decodes a reset reply body: n × obsSize f32 observations, u32 JSON length, JSON array of infos. */
export function decodeResetReply(
  body: Buffer,
  n: number,
  obsSize: number,
): { obs: Float32Array; infos: EnvInfo[] } {
  const obs = copyFloats(body, 0, n * obsSize);
  const o = 4 * n * obsSize;
  const jsonLength = body.readUInt32LE(o);
  const infos = JSON.parse(body.subarray(o + 4, o + 4 + jsonLength).toString('utf8')) as EnvInfo[];
  return { obs, infos };
}
