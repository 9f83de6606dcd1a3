// A Policy over an exported ONNX actor, run by onnxruntime-web (wasm) in Node and in the browser.
// The caller passes the model bytes and its metadata JSON (no fs or fetch here); a model whose env
// spec hash, role or sizes (in its metadata, and in the graph itself) do not match what the caller
// expects is refused with a clear message.
import * as ort from 'onnxruntime-web';
import type { Policy, PolicyRole } from './policy';

/** The metadata written next to each model by training/cascade_train/export.py. */
export interface PolicyMetadata {
  format: string;
  name: string;
  /** The env the actor was exported for ("catch", "throw"); older files only have `name`. */
  role?: string;
  onnx: string;
  opset: number;
  inputName: string;
  outputName: string;
  envSpecHash: string;
  observation: { names: string[]; low: number[]; high: number[] };
  action: { names: string[]; low: number[]; high: number[] };
  algorithm?: string;
  steps?: number;
  trainingSeconds?: number;
  evaluation?: Record<string, unknown> | null;
  [key: string]: unknown;
}

export const POLICY_FORMAT = 'cascade-policy/1';

export interface PolicyExpectation {
  role: PolicyRole;
  /** Hash of the env spec this build runs (policies/env-spec.json); the model must match it. */
  envSpecHash: string;
  obsSize: number;
  actionSize: number;
}

/** Checks a metadata object against what the caller runs; returns a message saying what differs. */
export function checkPolicyMetadata(
  metadata: unknown,
  expected: PolicyExpectation,
): { ok: true; metadata: PolicyMetadata } | { ok: false; message: string } {
  const where = `${expected.role} policy`;
  if (typeof metadata !== 'object' || metadata === null)
    return { ok: false, message: `${where}: metadata is not a JSON object` };
  const m = metadata as Partial<PolicyMetadata>;
  if (m.format !== POLICY_FORMAT)
    return {
      ok: false,
      message: `${where}: metadata format is ${JSON.stringify(m.format)}, expected "${POLICY_FORMAT}"`,
    };
  const role = m.role ?? m.name;
  if (role !== expected.role)
    return {
      ok: false,
      message: `${where}: the metadata is for the ${JSON.stringify(role)} role, expected "${expected.role}"`,
    };
  if (m.envSpecHash !== expected.envSpecHash)
    return {
      ok: false,
      message:
        `${where}: the model was trained on env spec ${String(m.envSpecHash)}, this build runs ` +
        `${expected.envSpecHash}; retrain or re-export it (docs/training.md)`,
    };
  const obsSize = m.observation?.names?.length;
  const actionSize = m.action?.names?.length;
  if (obsSize !== expected.obsSize || actionSize !== expected.actionSize)
    return {
      ok: false,
      message: `${where}: model takes ${obsSize} observations and gives ${actionSize} actions; the env has ${expected.obsSize} and ${expected.actionSize}`,
    };
  if (typeof m.inputName !== 'string' || typeof m.outputName !== 'string')
    return { ok: false, message: `${where}: metadata lacks inputName/outputName` };
  return { ok: true, metadata: m as PolicyMetadata };
}

/** A tensor's shape as written in a message: `[batch, 17]`; `[?]` when the model does not say. */
function shapeText(meta: ort.InferenceSession.ValueMetadata | undefined): string {
  if (!meta || !meta.isTensor || meta.shape.length === 0) return '[?]';
  return `[${meta.shape.join(', ')}]`;
}

/**
 * Why the graph itself does not fit `expected`, or null: its declared input and output shapes
 * must be [batch, obsSize] and [batch, actionSize], and one zero observation must give
 * actionSize values. (The metadata's sizes alone let a throw model served as catch.onnx through,
 * to fail on the first step.)
 */
async function graphProblem(
  session: ort.InferenceSession,
  m: PolicyMetadata,
  expected: PolicyExpectation,
): Promise<string | null> {
  const input = session.inputMetadata.find((v) => v.name === m.inputName);
  const output = session.outputMetadata.find((v) => v.name === m.outputName);
  const mismatch = (): string =>
    `the model's input ${m.inputName} is ${shapeText(input)} and its output ${m.outputName} ` +
    `${shapeText(output)}; the ${expected.role} env needs [batch, ${expected.obsSize}] and ` +
    `[batch, ${expected.actionSize}]`;
  const fits = (meta: ort.InferenceSession.ValueMetadata | undefined, size: number): boolean => {
    if (!meta || !meta.isTensor || meta.shape.length === 0) return true; // undeclared: probed below
    const last = meta.shape[meta.shape.length - 1];
    return meta.shape.length === 2 && (typeof last !== 'number' || last === size);
  };
  if (!fits(input, expected.obsSize) || !fits(output, expected.actionSize)) return mismatch();
  let values: number;
  try {
    const obs = new Float32Array(expected.obsSize);
    const out = await session.run({
      [m.inputName]: new ort.Tensor('float32', obs, [1, expected.obsSize]),
    });
    values = out[m.outputName].data.length;
  } catch (err) {
    return `${mismatch()} (a ${expected.obsSize}-value observation does not run: ${(err as Error).message.split('\n')[0]})`;
  }
  if (values !== expected.actionSize)
    return `${mismatch()} (one observation gives ${values} values)`;
  return null;
}

/** The model could not be used (spec mismatch, bad bytes, bad output); the message says why. */
export class PolicyLoadError extends Error {}

export interface OnnxPolicyOptions {
  modelBytes: Uint8Array;
  metadata: unknown;
  expected: PolicyExpectation;
  /** wasm threads (default 1: deterministic and cheap for a 2-layer MLP). */
  numThreads?: number;
  /** Where onnxruntime-web finds its wasm files, when not where it looks by default. */
  wasmPaths?: string;
}

/** The reused input tensor of one batch size: `obs` is its data, filled before each run. */
interface BatchTensors {
  obs: Float32Array;
  input: ort.Tensor;
}

const MAX_CACHED_BATCH_SIZES = 8;

export class OnnxPolicy implements Policy {
  readonly name: string;
  readonly role: PolicyRole;
  readonly obsSize: number;
  readonly actionSize: number;
  /** Runs one at a time: an onnxruntime-web session does not take overlapping runs. */
  private queue: Promise<unknown> = Promise.resolve();
  private readonly io = new Map<number, BatchTensors>();

  private constructor(
    private readonly session: ort.InferenceSession,
    readonly metadata: PolicyMetadata,
    expected: PolicyExpectation,
  ) {
    this.name = `learned:${expected.role}`;
    this.role = expected.role;
    this.obsSize = expected.obsSize;
    this.actionSize = expected.actionSize;
  }

  /** Loads a model; rejects with PolicyLoadError when it does not fit what the caller runs. */
  static async create(options: OnnxPolicyOptions): Promise<OnnxPolicy> {
    const checked = checkPolicyMetadata(options.metadata, options.expected);
    if (!checked.ok) throw new PolicyLoadError(checked.message);
    ort.env.wasm.numThreads = options.numThreads ?? 1;
    if (options.wasmPaths !== undefined) ort.env.wasm.wasmPaths = options.wasmPaths;
    let session: ort.InferenceSession;
    try {
      session = await ort.InferenceSession.create(options.modelBytes, {
        executionProviders: ['wasm'],
      });
    } catch (err) {
      throw new PolicyLoadError(
        `${options.expected.role} policy: onnxruntime-web cannot load the model: ${(err as Error).message}`,
      );
    }
    const m = checked.metadata;
    if (!session.inputNames.includes(m.inputName) || !session.outputNames.includes(m.outputName))
      throw new PolicyLoadError(
        `${options.expected.role} policy: model has inputs [${session.inputNames.join(', ')}] and outputs [${session.outputNames.join(', ')}], metadata says ${m.inputName} -> ${m.outputName}`,
      );
    const problem = await graphProblem(session, m, options.expected);
    if (problem !== null) {
      await session.release();
      throw new PolicyLoadError(`${options.expected.role} policy: ${problem}`);
    }
    return new OnnxPolicy(session, m, options.expected);
  }

  act(obs: Float32Array, batch: number): Promise<Float32Array> {
    if (obs.length !== batch * this.obsSize)
      return Promise.reject(
        new Error(
          `${this.name}: got ${obs.length} observation values for batch ${batch} × ${this.obsSize}`,
        ),
      );
    const run = this.queue.then(() => this.run(obs, batch));
    this.queue = run.catch(() => undefined);
    return run;
  }

  private async run(obs: Float32Array, batch: number): Promise<Float32Array> {
    const io = this.ioFor(batch);
    io.obs.set(obs);
    const out = await this.session.run({ [this.metadata.inputName]: io.input });
    const data = out[this.metadata.outputName].data as Float32Array;
    const actions = new Float32Array(batch * this.actionSize);
    for (let k = 0; k < actions.length; k++) {
      const a = data[k];
      if (!Number.isFinite(a))
        throw new Error(`${this.name}: the model produced ${a} for action ${k % this.actionSize}`);
      // The graph ends in tanh; the clamp only absorbs rounding at ±1.
      actions[k] = a > 1 ? 1 : a < -1 ? -1 : a;
    }
    return actions;
  }

  /**
   * The input tensor for a batch size, made once and reused: a fresh one per query costs ~5 µs of
   * onnxruntime-web glue and feeds the garbage collector (`cli bench`). (A preallocated output
   * tensor, `run(feeds, fetches)`, came back unfilled from the wasm backend: not used.)
   */
  private ioFor(batch: number): BatchTensors {
    let io = this.io.get(batch);
    if (!io) {
      const obs = new Float32Array(batch * this.obsSize);
      io = { obs, input: new ort.Tensor('float32', obs, [batch, this.obsSize]) };
      // Batch sizes are few (the director asks for 1 or 2, the evaluator for its episode count).
      if (this.io.size >= MAX_CACHED_BATCH_SIZES) this.io.clear();
      this.io.set(batch, io);
    }
    return io;
  }

  async dispose(): Promise<void> {
    await this.session.release();
  }
}
