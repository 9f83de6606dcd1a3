// `cli bench [--json] [--quick]`: speed of the full juggling loop (physics + both policies + director,
// 7 balls) plus the layers' own benchmarks (physics, notation, env server). Medians throughout.
import { parseArgs } from '../../args/args';
import { printJsonLine } from '../terminalText';
import { createJugglerSession } from '../../control/index';
import type { Policy } from '../../control/policy';
import { readCpuTimes, stealPercent } from '../cpuSteal';
import { measureThreadWakeMicros } from '../wakeLatency';
import { loadReferencePolicies, type PolicyPair } from '../../control/policyLoader';
import { loadPolicyFolder } from '../policyFolder';
import { CONTROLLERS } from '../controllerArgs';
import { reportFailure } from '../errorObject';

const USAGE = `usage: npm run -s cli -- bench [--json] [--quick] [--controller learned|reference] [--policies DIR]

Measures (medians):
  stepMicros       one 10 ms control step of the whole juggle: physics + both policies + director,
                   7 balls (pattern 7)
  policyMicros     one policy query (one arm's observation batch) inside that loop
  physicsMicros    the physics of one control step inside that loop (world.step), and
                   the physics layer's own benchPhysics() as physicsBench
  realtimeFactor   simulated seconds per wall second of the full loop (10000 / stepMicros)
  stepMicrosP10    the fastest tenth of the loop's windows: nearer the loop's own cost when the
                   machine is shared (cpuStealPercent: CPU time the VM's host took meanwhile)
  threadWakeMicros how long a sleeping thread takes to wake here (median; the host's state:
                   ~70 µs quiet, ~190 µs busy, with no steal counted)
plus the notation benchmark and the env server's envServerStepsPerSecond (64 envs a message, the
server on one thread, as training runs it).
  --controller C   policies for the loop: learned (default when policies/ has them) or reference
  --policies DIR   folder of the learned policies (default policies/)
  --quick          fewer repetitions (a smoke run)
  --json           one JSON object on stdout`;

function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

/** Wraps a policy to time each query, µs. */
function timed(p: Policy, samples: number[]): Policy {
  return {
    name: p.name,
    role: p.role,
    obsSize: p.obsSize,
    actionSize: p.actionSize,
    act: async (obs, batch) => {
      const t = performance.now();
      const out = await p.act(obs, batch);
      samples.push((performance.now() - t) * 1000);
      return out;
    },
  };
}

interface LoopBench {
  stepMicros: number;
  stepMicrosP10: number;
  /** Percent of the machine's CPU time the host stole during the loop (null: not Linux). */
  cpuStealPercent: number | null;
  policyMicros: number;
  /** Mean policy query, µs (the median hides a slow tail, which the step time does not). */
  policyMicrosMean: number;
  /** Policy queries per step, on average. */
  policyQueriesPerStep: number;
  physicsMicros: number;
  realtimeFactor: number;
  loopPattern: string;
  loopBalls: number;
  loopDrops: number;
  loopSteps: number;
}

/** The full loop on `7`: windows of steps, the median window mean per step. */
async function benchLoop(
  policies: PolicyPair,
  windows: number,
  perWindow: number,
): Promise<LoopBench> {
  const policySamples: number[] = [];
  const created = createJugglerSession({
    pattern: '7',
    policies: {
      catch: timed(policies.catch, policySamples),
      throw: timed(policies.throw, policySamples),
    },
  });
  if (!created.ok) throw new Error(created.message);
  const s = created.session;
  // Time the physics inside the loop by wrapping the world's step (the director calls it once).
  const world = (s as unknown as { world: { step(): void } }).world;
  const physicsStep = world.step.bind(world);
  let physicsMs = 0;
  world.step = () => {
    const t = performance.now();
    physicsStep();
    physicsMs += performance.now() - t;
  };
  for (let i = 0; i < 300; i++) await s.step(); // warm-up: the JIT and the start-up feeds
  const stepWindows: number[] = [];
  const physicsWindows: number[] = [];
  policySamples.length = 0;
  const cpuBefore = readCpuTimes();
  for (let w = 0; w < windows; w++) {
    physicsMs = 0;
    const t = performance.now();
    for (let i = 0; i < perWindow; i++) await s.step();
    stepWindows.push(((performance.now() - t) * 1000) / perWindow);
    physicsWindows.push((physicsMs * 1000) / perWindow);
  }
  const cpuSteal = stealPercent(cpuBefore, readCpuTimes());
  const stepMicros = median(stepWindows);
  const sorted = [...stepWindows].sort((a, b) => a - b);
  return {
    stepMicros,
    stepMicrosP10: sorted[Math.floor(0.1 * (sorted.length - 1))],
    cpuStealPercent: cpuSteal,
    policyMicros: median(policySamples),
    policyMicrosMean: policySamples.reduce((a, b) => a + b, 0) / Math.max(1, policySamples.length),
    policyQueriesPerStep: policySamples.length / (windows * perWindow),
    physicsMicros: median(physicsWindows),
    realtimeFactor: 10_000 / stepMicros,
    loopPattern: '7',
    loopBalls: s.liveBalls(),
    loopDrops: s.stats().drops,
    loopSteps: windows * perWindow,
  };
}

/** Imports a layer's benchmark lazily; null plus a note when it is not there (yet). */
async function optional<T>(
  what: string,
  load: () => Promise<T>,
  notes: string[],
): Promise<T | null> {
  try {
    return await load();
  } catch (e) {
    notes.push(`${what}: not measured (${(e as Error).message.split('\n')[0]})`);
    return null;
  }
}

export async function run(argv: string[]): Promise<number> {
  const { flags } = parseArgs(
    argv,
    {
      json: { type: 'boolean', default: false },
      quick: { type: 'boolean', default: false },
      controller: { type: 'string', choices: CONTROLLERS },
      policies: { type: 'string' },
      help: { type: 'boolean', default: false },
    },
    USAGE,
  );
  if (flags.help) {
    process.stdout.write(USAGE + '\n');
    return 0;
  }
  const quick = Boolean(flags.quick);
  const notes: string[] = [];
  const want = flags.controller === undefined ? 'learned' : String(flags.controller);
  let loaded =
    want === 'learned'
      ? await loadPolicyFolder(flags.policies === undefined ? 'policies' : String(flags.policies))
      : await loadReferencePolicies();
  let controller = want;
  // Only the default folder falls back: a folder asked for by name must load.
  if (!loaded.ok && flags.controller === undefined && flags.policies === undefined) {
    notes.push(
      `learned policies unavailable (${loaded.message}); the loop used the reference controller`,
    );
    loaded = await loadReferencePolicies();
    controller = 'reference';
  }
  if (!loaded.ok) {
    reportFailure('bench', Boolean(flags.json), 'no-policy', loaded.message);
    return 1;
  }
  const threadWakeMicros = await measureThreadWakeMicros(quick ? 50 : 200);
  const loop = await benchLoop(loaded.policies, quick ? 5 : 21, quick ? 100 : 300);

  const physics = await optional(
    'physicsBench (src/sim/bench.ts benchPhysics)',
    async () => {
      const mod = (await import('../../sim/bench' as string)) as {
        benchPhysics: () => Record<string, number>;
      };
      return mod.benchPhysics();
    },
    notes,
  );
  const notation = await optional(
    'notation (src/siteswap/bench.ts benchNotation)',
    async () =>
      (await import('../../siteswap/bench')).benchNotation() as unknown as Record<string, number>,
    notes,
  );
  const server = await optional(
    'envServerStepsPerSecond (src/server/bench.ts benchEnvServer)',
    async () => (await import('../../server/bench')).benchEnvServer(quick ? { messages: 200 } : {}),
    notes,
  );

  const result = {
    ...loop,
    threadWakeMicros,
    controller,
    physicsBench: physics,
    notation,
    envServerStepsPerSecond: server?.envServerStepsPerSecond ?? null,
    envServer: server,
    notes,
  };
  if (flags.json) printJsonLine(result);
  else {
    const f = (x: number) => x.toFixed(1);
    process.stdout.write(
      [
        `full loop (pattern 7, ${loop.loopBalls} balls in play, ${controller} controller): ${f(loop.stepMicros)} µs/step, ${f(loop.realtimeFactor)}x real time`,
        `  policy query ${f(loop.policyMicros)} µs, physics ${f(loop.physicsMicros)} µs per step; fastest tenth of windows ${f(loop.stepMicrosP10)} µs/step; CPU stolen by the host meanwhile ${loop.cpuStealPercent === null ? 'unknown' : f(loop.cpuStealPercent) + ' %'}; a sleeping thread wakes in ${f(threadWakeMicros)} µs`,
        `physicsBench: ${JSON.stringify(physics)}`,
        `notation: ${JSON.stringify(notation)}`,
        `envServerStepsPerSecond: ${server?.envServerStepsPerSecond ?? 'null'}`,
        ...notes.map((n) => `note: ${n}`),
      ].join('\n') + '\n',
    );
  }
  return 0;
}
