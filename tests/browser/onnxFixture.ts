// Small ONNX actors built in the test (seeded random weights), so the browser tests and benchmark can
// exercise the learned-policy path (fetch, onnxruntime-web wasm, session steps) without trained
// policies: `action = tanh(obs · W)`, or an MLP of the thesis's size (512, 256 ReLU, tanh out).
// Written as ONNX protobuf by hand: ModelProto → GraphProto (MatMul, Add, Relu, Tanh).
import { mulberry32, signedUnit } from '../../src/sim/random';
import { currentEnvSpec } from '../../src/env/spec';

/** Protobuf writer for the few field kinds ONNX needs. */
class Pb {
  private bytes: number[] = [];

  private varint(v: number): void {
    let n = BigInt(v);
    do {
      let b = Number(n & 0x7fn);
      n >>= 7n;
      if (n > 0n) b |= 0x80;
      this.bytes.push(b);
    } while (n > 0n);
  }

  private key(field: number, wire: number): void {
    this.varint((field << 3) | wire);
  }

  int(field: number, v: number): this {
    this.key(field, 0);
    this.varint(v);
    return this;
  }

  bytesField(field: number, data: Uint8Array): this {
    this.key(field, 2);
    this.varint(data.length);
    for (const b of data) this.bytes.push(b);
    return this;
  }

  str(field: number, s: string): this {
    return this.bytesField(field, new TextEncoder().encode(s));
  }

  msg(field: number, m: Pb): this {
    return this.bytesField(field, m.done());
  }

  done(): Uint8Array {
    return Uint8Array.from(this.bytes);
  }
}

const FLOAT = 1;

function valueInfo(name: string, dims: (number | string)[]): Pb {
  const shape = new Pb();
  for (const d of dims)
    shape.msg(1, typeof d === 'number' ? new Pb().int(1, d) : new Pb().str(2, d));
  const tensorType = new Pb().int(1, FLOAT).msg(2, shape);
  return new Pb().str(1, name).msg(2, new Pb().msg(1, tensorType));
}

/** Deterministic weights in [-scale, scale] (mulberry32). */
function weights(count: number, seed: number, scale: number): Float32Array {
  const rng = mulberry32(seed);
  return Float32Array.from({ length: count }, () => signedUnit(rng) * scale);
}

function initializer(name: string, dims: number[], data: Float32Array): Pb {
  const t = new Pb();
  for (const d of dims) t.int(1, d);
  return t.int(2, FLOAT).str(8, name).bytesField(9, new Uint8Array(data.buffer));
}

function node(op: string, inputs: string[], output: string): Pb {
  const n = new Pb();
  for (const i of inputs) n.str(1, i);
  return n.str(2, output).str(3, `${op}_${output}`).str(4, op);
}

/**
 * ONNX bytes of an MLP actor: input `obs` [batch, obsSize] → hidden ReLU layers → tanh → `action`
 * [batch, actionSize]. With `hidden = []` it is `tanh(obs · W)`.
 */
export function mlpModel(
  obsSize: number,
  hidden: number[],
  actionSize: number,
  seed: number,
): Uint8Array {
  const graph = new Pb();
  const sizes = [obsSize, ...hidden, actionSize];
  let x = 'obs';
  const inits: Pb[] = [];
  for (let l = 0; l + 1 < sizes.length; l++) {
    const [n, m] = [sizes[l], sizes[l + 1]];
    inits.push(initializer(`W${l}`, [n, m], weights(n * m, seed + l, 1 / Math.sqrt(n))));
    graph.msg(1, node('MatMul', [x, `W${l}`], `mm${l}`));
    x = `mm${l}`;
    if (l + 2 < sizes.length) {
      inits.push(initializer(`b${l}`, [m], weights(m, seed + 100 + l, 0.01)));
      graph.msg(1, node('Add', [x, `b${l}`], `add${l}`));
      graph.msg(1, node('Relu', [`add${l}`], `relu${l}`));
      x = `relu${l}`;
    }
  }
  graph.msg(1, node('Tanh', [x], 'action'));
  graph.str(2, 'fixture-actor');
  for (const i of inits) graph.msg(5, i);
  graph.msg(11, valueInfo('obs', ['batch', obsSize]));
  graph.msg(12, valueInfo('action', ['batch', actionSize]));
  return modelBytes(graph);
}

/** A graph wrapped as an ONNX model (ir_version 8, opset 17). */
function modelBytes(graph: Pb): Uint8Array {
  return new Pb()
    .int(1, 8) // ir_version 8
    .str(2, 'cascade-browser-test')
    .msg(7, graph)
    .msg(8, new Pb().str(1, '').int(2, 17)) // opset 17
    .done();
}

/**
 * ONNX bytes of an actor that loads (its shapes fit) but answers NaN to every observation:
 * `action = sqrt(obs · 0 − 1)`. For the tests of a policy failing while juggling.
 */
export function nanModel(obsSize: number, actionSize: number): Uint8Array {
  const graph = new Pb();
  graph.msg(1, node('MatMul', ['obs', 'W0'], 'mm0'));
  graph.msg(1, node('Add', ['mm0', 'b0'], 'add0'));
  graph.msg(1, node('Sqrt', ['add0'], 'action'));
  graph.str(2, 'nan-actor');
  graph.msg(5, initializer('W0', [obsSize, actionSize], new Float32Array(obsSize * actionSize)));
  graph.msg(5, initializer('b0', [actionSize], new Float32Array(actionSize).fill(-1)));
  graph.msg(11, valueInfo('obs', ['batch', obsSize]));
  graph.msg(12, valueInfo('action', ['batch', actionSize]));
  return modelBytes(graph);
}

/** ONNX bytes of `action = tanh(obs · W)` (the smallest loadable actor). */
export function linearTanhModel(obsSize: number, actionSize: number, seed: number): Uint8Array {
  return mlpModel(obsSize, [], actionSize, seed);
}

/** The metadata export.py writes beside a model, for a fixture actor of `role`. */
export function fixtureMetadata(
  role: 'catch' | 'throw',
  envSpecHash: string = currentEnvSpec().sha256,
): Record<string, unknown> {
  const spec = currentEnvSpec();
  return {
    format: 'cascade-policy/1',
    name: role,
    role,
    onnx: `${role}.onnx`,
    opset: 17,
    inputName: 'obs',
    outputName: 'action',
    envSpecHash,
    observation: spec.envs[role].observation,
    action: spec.envs[role].action,
  };
}
