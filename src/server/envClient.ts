// A TypeScript client for the env server: spawns it as a child process and exchanges frames with
// it. Used by the benchmark and the tests; the Python trainer has its own client (training/).
import { spawn, type ChildProcessByStdio } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import type { Readable, Writable } from 'node:stream';
import {
  decodeResetReply,
  decodeStepReply,
  encodeFrame,
  encodeResetRequest,
  encodeStepRequest,
  HEADER_BYTES,
  OP_CLOSE,
  OP_ERROR,
  OP_SPEC,
  type EnvInfo,
  type ServerSpec,
  type StepReply,
} from './protocol';

/** Path of the server's TypeScript entry point, next to this file (runs under tsx). */
export const ENV_SERVER_ENTRY = fileURLToPath(new URL('./envServer.ts', import.meta.url));
/** What clients start: the launcher that bundles the entry point and runs it (faster steps). */
export const ENV_SERVER_LAUNCHER = fileURLToPath(
  new URL('../../scripts/env-server.mjs', import.meta.url),
);

export interface EnvServerOptions {
  env: string;
  numEnvs: number;
  seed?: number;
  config?: Record<string, unknown>;
  /** Start the server with --no-reference: it refuses reference-action requests. */
  refuseReference?: boolean;
}

/** The server answered with an error frame (the message says what and where). */
export class EnvServerError extends Error {}
/** The server process exited or its pipe closed while a reply was awaited. */
export class EnvServerDied extends Error {}

interface Waiter {
  resolve: (frame: { op: number; body: Buffer }) => void;
  reject: (err: Error) => void;
}

export class EnvServerClient {
  private pending: Buffer = Buffer.alloc(0);
  private readonly waiters: Waiter[] = [];
  private stderrTail = '';
  private dead: Error | null = null;
  obsSize = 0;
  actionSize = 0;

  private constructor(
    private readonly child: ChildProcessByStdio<Writable, Readable, Readable>,
    readonly numEnvs: number,
  ) {
    child.stdout.on('data', (chunk: Buffer) => this.onData(chunk));
    child.stderr.on('data', (chunk: Buffer) => {
      this.stderrTail = (this.stderrTail + chunk.toString('utf8')).slice(-4000);
    });
    child.on('exit', (code, signal) => {
      this.fail(
        new EnvServerDied(
          `env server exited (${signal ? `signal ${signal}` : `code ${code}`})` +
            (this.stderrTail ? `: ${this.stderrTail.trim()}` : ''),
        ),
      );
    });
    child.stdin.on('error', (err) =>
      this.fail(new EnvServerDied(`env server stdin: ${err.message}`)),
    );
  }

  /** Starts a server and reads its spec. */
  static async start(options: EnvServerOptions): Promise<EnvServerClient> {
    const args = [
      ENV_SERVER_LAUNCHER,
      '--env',
      options.env,
      '--envs',
      String(options.numEnvs),
      '--seed',
      String(options.seed ?? 0),
      '--config',
      JSON.stringify(options.config ?? {}),
      ...(options.refuseReference ? ['--no-reference'] : []),
    ];
    const child = spawn(process.execPath, args, { stdio: ['pipe', 'pipe', 'pipe'] });
    const client = new EnvServerClient(child, options.numEnvs);
    const spec = await client.spec();
    client.obsSize = spec.obsSize;
    client.actionSize = spec.actionSize;
    return client;
  }

  get pid(): number | undefined {
    return this.child.pid;
  }

  private fail(err: Error): void {
    if (!this.dead) this.dead = err;
    while (this.waiters.length > 0) this.waiters.shift()!.reject(this.dead);
  }

  private onData(chunk: Buffer): void {
    this.pending = this.pending.length === 0 ? chunk : Buffer.concat([this.pending, chunk]);
    while (this.pending.length >= HEADER_BYTES) {
      const length = this.pending.readUInt32LE(0);
      if (this.pending.length < HEADER_BYTES + length) return;
      const op = this.pending.readUInt32LE(4);
      const body = this.pending.subarray(HEADER_BYTES, HEADER_BYTES + length);
      this.pending = this.pending.subarray(HEADER_BYTES + length);
      const waiter = this.waiters.shift();
      if (waiter) waiter.resolve({ op, body });
    }
  }

  /** Sends raw bytes and waits for one reply frame; error frames reject with EnvServerError. */
  async request(bytes: Buffer, expectOp?: number): Promise<Buffer> {
    if (this.dead) throw this.dead;
    const reply = new Promise<{ op: number; body: Buffer }>((resolve, reject) =>
      this.waiters.push({ resolve, reject }),
    );
    this.child.stdin.write(bytes);
    const { op, body } = await reply;
    if (op === OP_ERROR) throw new EnvServerError(body.toString('utf8'));
    if (expectOp !== undefined && op !== expectOp)
      throw new EnvServerError(`expected reply opcode ${expectOp}, got ${op}`);
    return body;
  }

  async spec(): Promise<ServerSpec> {
    const body = await this.request(encodeFrame(OP_SPEC), OP_SPEC);
    return JSON.parse(body.toString('utf8')) as ServerSpec;
  }

  async reset(seeds?: (number | null)[]): Promise<{ obs: Float32Array; infos: EnvInfo[] }> {
    const s = seeds ?? new Array<number | null>(this.numEnvs).fill(null);
    const body = await this.request(encodeResetRequest(s));
    return decodeResetReply(body, this.numEnvs, this.obsSize);
  }

  async step(actions: Float32Array): Promise<StepReply> {
    const body = await this.request(encodeStepRequest(actions, this.numEnvs));
    return decodeStepReply(body, this.numEnvs, this.obsSize);
  }

  /** Asks the server to exit and waits for it. */
  async close(): Promise<void> {
    if (this.dead) return;
    const exited = new Promise<void>((resolve) => this.child.once('exit', () => resolve()));
    try {
      await this.request(encodeFrame(OP_CLOSE), OP_CLOSE);
    } catch {
      // Already gone: nothing to close.
    }
    this.child.stdin.end();
    await exited;
  }

  /** Kills the server process (tests use it to check that death is seen at once). */
  kill(): void {
    this.child.kill('SIGKILL');
  }
}
