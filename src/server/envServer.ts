// The env server: `npm run -s env-server -- --env catch --envs 64 [--seed S] [--config JSON]`.
// Hosts N envs and answers the binary batched protocol of docs/env-server.md on stdin/stdout;
// stdout carries only frames, diagnostics go to stderr. Exits when stdin closes or on `close`.
import { parseArgs, UsageError } from '../args/args';
import type { Env } from '../env/types';
import { lookupEnvKind } from './envRegistry';
import { LocalEnvBatch } from './envBatch';
import { EnvServerCore } from './envServerCore';
import { encodeFrame, HEADER_BYTES, MAX_BODY_BYTES, OP_ERROR } from './protocol';

const USAGE = `usage: npm run -s env-server -- --env NAME [--envs N] [--seed S] [--config JSON]

Hosts N environments speaking the binary protocol of docs/env-server.md on stdin/stdout.
  --env NAME     environment to host (catch, throw, test-reach)
  --envs N       number of environments (default 1, at most 4096)
  --seed S       base seed, 0 to 2^52; env i is created with seed S + i (default 0)
  --config JSON  env config object passed to every env (default {})
  --no-reference refuse reference-action requests (op 5): a run that learns from the reward alone`;

const MAX_ENVS = 4096;
/**
 * The largest base seed: env i gets S + i, which must stay an exact integer (the env's generator
 * takes it modulo 2^32). Wide, because a trainer reopens its envs at seed + steps so far.
 */
const MAX_SEED = 2 ** 52;

/**
 * Splits the byte stream on stdin into frames and answers each in order. Each frame's bytes are
 * copied once into a buffer of its announced size (reading is linear in the frame size), and
 * reading stops while stdout is full (a client that stops reading stops the server).
 */
function serve(core: EnvServerCore): void {
  const header = Buffer.alloc(HEADER_BYTES);
  let headerFilled = 0;
  let body: Buffer | null = null;
  let bodyFilled = 0;
  let op = 0;
  /** Bytes read but not yet parsed, while stdout drains. */
  let backlog: Buffer | null = null;
  let stopped = false;

  const fail = (message: string): void => {
    process.stderr.write(`env-server: ${message}\n`);
    process.stdout.write(encodeFrame(OP_ERROR, Buffer.from(message, 'utf8')));
    process.exitCode = 2;
    stopped = true;
    process.stdin.destroy();
  };

  /** Parses `chunk` from `offset`; returns where it stopped if stdout is full, else -1. */
  const consume = (chunk: Buffer, offset: number): number => {
    let at = offset;
    while (at < chunk.length && !stopped) {
      if (body === null) {
        const n = Math.min(HEADER_BYTES - headerFilled, chunk.length - at);
        chunk.copy(header, headerFilled, at, at + n);
        headerFilled += n;
        at += n;
        if (headerFilled < HEADER_BYTES) break;
        const bodyLength = header.readUInt32LE(0);
        op = header.readUInt32LE(4);
        headerFilled = 0;
        if (bodyLength > MAX_BODY_BYTES) {
          // The length field is garbage, so frame boundaries are lost: say so and stop.
          fail(
            `framing error: body length ${bodyLength} exceeds ${MAX_BODY_BYTES} bytes (opcode ${op}); closing`,
          );
          return -1;
        }
        body = Buffer.allocUnsafe(bodyLength);
        bodyFilled = 0;
      }
      const n = Math.min(body.length - bodyFilled, chunk.length - at);
      chunk.copy(body, bodyFilled, at, at + n);
      bodyFilled += n;
      at += n;
      if (bodyFilled < body.length) break;
      const frame = body;
      body = null;
      const { reply, close } = core.handle(op, frame);
      const room = process.stdout.write(reply);
      if (close) {
        stopped = true;
        process.stdin.destroy();
        return -1;
      }
      if (!room) return at;
    }
    return -1;
  };

  const onData = (chunk: Buffer): void => {
    const rest = consume(chunk, 0);
    if (rest < 0 || rest >= chunk.length) return;
    backlog = chunk.subarray(rest);
    process.stdin.pause();
  };
  process.stdout.on('drain', () => {
    // Parse what was read before stdout filled, then read on.
    while (backlog && !stopped) {
      const chunk: Buffer = backlog;
      backlog = null;
      const rest = consume(chunk, 0);
      if (rest >= 0 && rest < chunk.length) {
        backlog = chunk.subarray(rest);
        return;
      }
    }
    if (!stopped) process.stdin.resume();
  });
  process.stdin.on('data', onData);
  process.stdin.on('end', () => {
    if (stopped) return;
    const inside = body !== null ? HEADER_BYTES + bodyFilled : headerFilled;
    if (inside > 0)
      fail(
        `framing error: stdin closed inside a frame (${inside} of ${body !== null ? HEADER_BYTES + body.length : HEADER_BYTES} bytes, opcode ${body !== null ? op : 'unread'})`,
      );
  });
}

async function main(argv: string[]): Promise<number> {
  let parsed;
  try {
    parsed = parseArgs(
      argv,
      {
        env: { type: 'string' },
        envs: { type: 'number', integer: true, min: 1, max: MAX_ENVS, default: 1 },
        seed: { type: 'number', integer: true, min: 0, max: MAX_SEED, default: 0 },
        config: { type: 'string', default: '{}' },
        workers: {
          type: 'number',
          removed: 'the envs step on one thread (docs/env-server.md, "One thread")',
        },
        'no-reference': { type: 'boolean' },
        help: { type: 'boolean' },
      },
      USAGE,
    );
  } catch (err) {
    if (err instanceof UsageError) {
      process.stderr.write(`env-server: ${err.message}\n\n${USAGE}\n`);
      return 2;
    }
    throw err;
  }
  const { flags } = parsed;
  if (flags.help) {
    process.stderr.write(USAGE + '\n');
    return 0;
  }
  const fail = (message: string): number => {
    process.stderr.write(`env-server: ${message}\n\n${USAGE}\n`);
    return 2;
  };
  if (typeof flags.env !== 'string') return fail('--env is required');
  const numEnvs = flags.envs as number;
  const seed = flags.seed as number;
  let config: Record<string, unknown>;
  try {
    config = JSON.parse(flags.config as string) as Record<string, unknown>;
  } catch (err) {
    return fail(`--config is not valid JSON: ${(err as Error).message}`);
  }
  if (typeof config !== 'object' || config === null || Array.isArray(config))
    return fail('--config must be a JSON object');
  const found = await lookupEnvKind(flags.env);
  if (!found.ok) return fail(found.message);
  let batch: LocalEnvBatch;
  try {
    const create = (i: number): Env => found.kind.create(i, seed + i, config);
    batch = new LocalEnvBatch(Array.from({ length: numEnvs }, (_, i) => create(i)));
  } catch (err) {
    return fail(`cannot create env "${flags.env}": ${(err as Error).message}`);
  }
  process.stdin.on('close', () => batch.close());
  serve(
    new EnvServerCore(
      flags.env,
      batch,
      found.kind.spec,
      found.kind.reference,
      flags['no-reference'] === true,
    ),
  );
  return 0;
}

main(process.argv.slice(2)).then(
  (code) => {
    if (code !== 0) process.exit(code);
  },
  (err: unknown) => {
    process.stderr.write(`env-server: internal error: ${(err as Error)?.message ?? String(err)}\n`);
    process.exit(3);
  },
);
