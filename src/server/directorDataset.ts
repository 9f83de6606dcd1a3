// DAgger on the juggler itself: runs the director with the learned policies on patterns it is NOT
// evaluated on (period 6 by default; the issue-5 targets and the sweep have period <= 5), records
// every observation each policy is queried with, and labels it with the reference controller's
// action for that observation. training/cascade_train/director_dagger.py refits a policy on it.
//   npx tsx src/server/directorDataset.ts --out-catch FILE [--out-throw FILE] [--patterns N] ...
// Format (cascade-labels-dataset/1): one JSON header line, then little-endian float32 arrays,
// each rows × width: obs, reference_action.
import { parseArgs, UsageError } from '../cli/args';
import { writeDatasetFile } from './datasetFile';
import { loadPolicyFolder } from '../cli/policyFolder';
import { createJugglerSession } from '../control/index';
import type { Policy, PolicyRole } from '../control/policy';
import { createReferencePolicies, type ReferencePolicy } from '../control/reference';
import { generatePatterns } from '../siteswap/generate';
import { mulberry32, signedUnit } from '../sim/random';

const USAGE = `usage: npx tsx src/server/directorDataset.ts --out-catch FILE [--out-throw FILE] [options]

  --patterns N        patterns to juggle, drawn from the generator (default 300)
  --period P          their period (default 6: none of the evaluated patterns has it)
  --max-throw H       their highest throw (default 9)
  --seconds S         simulated seconds per pattern (default 10)
  --seed S            draws the patterns, hand periods and winds (default 1)
  --policies DIR      the learned policies to run (default policies)
  --every K           keep every K-th query of a role (default 1)
  --wind-max W        a wind drawn uniformly in [-W, W] m/s² per pattern (default 0)`;

interface Recorded {
  obs: number[];
  labels: number[];
  rows: number;
}

/** Wraps `p` so every queried observation batch is stored with the reference's labels. */
function recording(p: Policy, reference: ReferencePolicy, store: Recorded, every: number): Policy {
  let k = 0;
  return {
    name: p.name,
    role: p.role,
    obsSize: p.obsSize,
    actionSize: p.actionSize,
    act: (obs, batch) => {
      if (k++ % every === 0) {
        const labels = reference.actSync(obs, batch);
        for (let i = 0; i < obs.length; i++) store.obs.push(obs[i]);
        for (let i = 0; i < labels.length; i++) store.labels.push(labels[i]);
        store.rows += batch;
      }
      return p.act(obs, batch);
    },
  };
}

function writeLabels(
  path: string,
  role: PolicyRole,
  store: Recorded,
  obsSize: number,
  actionSize: number,
  extra: Record<string, unknown>,
): void {
  const header = {
    format: 'cascade-labels-dataset/1',
    role,
    rows: store.rows,
    obsSize,
    actionSize,
    arrays: ['obs', 'reference_action'],
    ...extra,
  };
  const floats = Float32Array.from([...store.obs, ...store.labels]);
  writeDatasetFile(path, header, floats);
  process.stderr.write(`${path}: ${JSON.stringify(header)}\n`);
}

async function main(argv: string[]): Promise<number> {
  const { flags } = parseArgs(
    argv,
    {
      'out-catch': { type: 'string' },
      'out-throw': { type: 'string' },
      patterns: { type: 'number', default: 300 },
      period: { type: 'number', default: 6 },
      'max-throw': { type: 'number', default: 9 },
      seconds: { type: 'number', default: 10 },
      seed: { type: 'number', default: 1 },
      policies: { type: 'string', default: 'policies' },
      every: { type: 'number', default: 1 },
      'wind-max': { type: 'number', default: 0 },
    },
    USAGE,
  );
  const outCatch = flags['out-catch'];
  const outThrow = flags['out-throw'];
  if (typeof outCatch !== 'string' && typeof outThrow !== 'string')
    throw new UsageError('give --out-catch and/or --out-throw', USAGE);
  const count = flags.patterns as number;
  const period = flags.period as number;
  const maxThrow = flags['max-throw'] as number;
  const seconds = flags.seconds as number;
  const every = flags.every as number;
  if (!Number.isInteger(count) || count < 1) throw new UsageError('--patterns must be >= 1', USAGE);
  if (!(seconds > 0)) throw new UsageError('--seconds must be > 0', USAGE);
  if (!Number.isInteger(every) || every < 1) throw new UsageError('--every must be >= 1', USAGE);
  const windMax = flags['wind-max'] as number;
  if (!(windMax >= 0)) throw new UsageError('--wind-max must be >= 0', USAGE);

  const loaded = await loadPolicyFolder(String(flags.policies));
  if (!loaded.ok) {
    process.stderr.write(`directorDataset: ${loaded.message}\n`);
    return 1;
  }
  const reference = createReferencePolicies();
  const pool: string[] = [];
  for (let balls = 1; balls <= maxThrow; balls++)
    for (const g of generatePatterns({ balls, maxThrow, period })) pool.push(g.text);
  if (pool.length === 0) throw new UsageError('no pattern has that period and max throw', USAGE);
  const rng = mulberry32(flags.seed as number);
  const stores = {
    catch: { obs: [], labels: [], rows: 0 } as Recorded,
    throw: { obs: [], labels: [], rows: 0 } as Recorded,
  };
  const started = performance.now();
  let drops = 0;
  let sustained = 0;
  const chosen: string[] = [];
  for (let n = 0; n < count; n++) {
    const pattern = pool[Math.floor(rng() * pool.length)];
    chosen.push(pattern);
    // Hand periods across the range the envs are trained on (0.4–0.6 s).
    const handPeriodS = 0.44 + 0.12 * rng();
    const windMps2 = windMax > 0 ? windMax * signedUnit(rng) : 0;
    const created = createJugglerSession({
      pattern,
      options: { handPeriodS, windMps2 },
      policies: {
        catch: recording(loaded.policies.catch, reference.catch, stores.catch, every),
        throw: recording(loaded.policies.throw, reference.throw, stores.throw, every),
      },
    });
    if (!created.ok) continue;
    const s = created.session;
    const steps = Math.round(seconds / 0.01);
    for (let i = 0; i < steps && s.faultMessage() === null; i++) await s.step();
    // The session hands a failing policy's role to the reference controller; rows recorded on
    // from there would not come from the learned policy's states, so stop as a throw used to.
    const replaced = s.policyNotices()[0];
    if (replaced) {
      process.stderr.write(`directorDataset: ${pattern}: ${replaced.message}\n`);
      return 1;
    }
    const d = s.stats().drops;
    drops += d;
    if (d === 0) sustained++;
    if ((n + 1) % 25 === 0)
      process.stderr.write(
        `directorDataset: ${n + 1}/${count} patterns, ${stores.catch.rows} catch rows, ${stores.throw.rows} throw rows, ${sustained} sustained\n`,
      );
  }
  const extra = {
    patterns: count,
    period,
    maxThrow,
    secondsPerPattern: seconds,
    seed: flags.seed,
    every,
    windMax,
    sustained,
    drops,
    policies: String(flags.policies),
    wallSeconds: Math.round((performance.now() - started) / 100) / 10,
    command: `npx tsx src/server/directorDataset.ts ${argv.join(' ')}`,
  };
  const w = loaded.policies;
  if (typeof outCatch === 'string')
    writeLabels(outCatch, 'catch', stores.catch, w.catch.obsSize, w.catch.actionSize, extra);
  if (typeof outThrow === 'string')
    writeLabels(outThrow, 'throw', stores.throw, w.throw.obsSize, w.throw.actionSize, extra);
  return 0;
}

main(process.argv.slice(2)).then(
  (code) => {
    process.exitCode = code;
  },
  (err: unknown) => {
    if (err instanceof UsageError) {
      process.stderr.write(`directorDataset: ${err.message}\n\n${err.usage}\n`);
      process.exitCode = 2;
    } else {
      process.stderr.write(`directorDataset: ${(err as Error).message}\n`);
      process.exitCode = 1;
    }
  },
);
