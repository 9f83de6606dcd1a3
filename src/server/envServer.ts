// The env server: `npm run -s env-server -- --env catch --envs 64 [--seed S] [--config JSON]`.
// Hosts N envs and answers the binary batched protocol of docs/env-server.md on stdin/stdout;
// stdout carries only frames, diagnostics go to stderr. Exits when stdin closes or on `close`.
import { parseArgs, UsageError } from '../cli/args';
import type { Env } from '../env/types';
import { lookupEnvKind } from './envRegistry';
import { LocalEnvBatch } from './envBatch';
import { EnvServerCore } from './envServerCore';
import { encodeFrame, HEADER_BYTES, MAX_BODY_BYTES, OP_ERROR } from './protocol';

const USAGE = `usage: npm run -s env-server -- --env NAME [--envs N] [--seed S] [--config JSON]

Hosts N environments speaking the binary protocol of docs/env-server.md on stdin/stdout.
  --env NAME     environment to host (catch, throw, test-reach)
  --envs N       number of environments (default 1, at most 4096)
  --seed S       base seed; env i is created with seed S + i (default 0)
  --config JSON  env config object passed to every env (default {})
  --no-reference refuse reference-action requests (op 5): a run that learns from the reward alone`;

const MAX_ENVS = 4096;

/** Splits the byte stream on stdin into frames and answers each in order. */
function serve(core: EnvServerCore): void {
  let pending: Buffer = Buffer.alloc(0);
  const write = (frame: Buffer): void => {
    process.stdout.write(frame);
  };
  process.stdin.on('data', (chunk: Buffer) => {
    pending = pending.length === 0 ? chunk : Buffer.concat([pending, chunk]);
    while (pending.length >= HEADER_BYTES) {
      const bodyLength = pending.readUInt32LE(0);
      const op = pending.readUInt32LE(4);
      if (bodyLength > MAX_BODY_BYTES) {
        // The length field is garbage, so frame boundaries are lost: say so and stop.
        const message = `framing error: body length ${bodyLength} exceeds ${MAX_BODY_BYTES} bytes (opcode ${op}); closing`;
        process.stderr.write(`env-server: ${message}\n`);
        write(encodeFrame(OP_ERROR, Buffer.from(message, 'utf8')));
        process.exitCode = 2;
        process.stdin.destroy();
        return;
      }
      if (pending.length < HEADER_BYTES + bodyLength) break;
      const body = pending.subarray(HEADER_BYTES, HEADER_BYTES + bodyLength);
      pending = pending.subarray(HEADER_BYTES + bodyLength);
      const { reply, close } = core.handle(op, body);
      write(reply);
      if (close) {
        process.stdin.destroy();
        return;
      }
    }
  });
  process.stdin.on('end', () => {
    if (pending.length > 0)
      process.stderr.write(`env-server: stdin closed inside a frame (${pending.length} bytes)\n`);
  });
}

async function main(argv: string[]): Promise<number> {
  let parsed;
  try {
    parsed = parseArgs(
      argv,
      {
        env: { type: 'string' },
        envs: { type: 'number', default: 1 },
        seed: { type: 'number', default: 0 },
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
  if (!Number.isInteger(numEnvs) || numEnvs < 1 || numEnvs > MAX_ENVS)
    return fail(`--envs must be an integer in 1..${MAX_ENVS}, got ${numEnvs}`);
  const seed = flags.seed as number;
  if (!Number.isInteger(seed)) return fail(`--seed must be an integer, got ${seed}`);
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
