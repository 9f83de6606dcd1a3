// Writes the reference controller's transitions on the catch or throw env, for the trainer's
// behaviour-cloning warm start (training/cascade_train/bc.py reads the format written here):
//   npx tsx src/server/referenceDataset.ts --env catch --episodes 3000 --seed 100 --noise 0.1 --out FILE
// Format: one JSON header line, then little-endian float32 arrays, each transitions × width:
// obs, action (executed), reward, next_obs, terminated, truncated, reference_action (the label).
import { parseArgs, UsageError } from '../cli/args';
import { writeDatasetFile } from './datasetFile';
import { createEnv, type EnvName } from '../env';
import { createReferencePolicies } from '../control/reference';
import { mulberry32, normal } from '../sim/random';

const USAGE = `usage: npx tsx src/server/referenceDataset.ts --env catch|throw --out FILE [--episodes N] [--seed S] [--noise SIGMA]

  --episodes N   episodes to record (default 3000)
  --seed S       episode i is reset with seed S * 100003 + i (default 100)
  --noise SIGMA  Gaussian noise added to the executed action in half of the episodes (default 0.1),
                 so the data covers states slightly off the reference's own path (DART-style);
                 the label is always the reference's clean action`;

function main(argv: string[]): number {
  const { flags } = parseArgs(
    argv,
    {
      env: { type: 'string' },
      out: { type: 'string' },
      episodes: { type: 'number', default: 3000 },
      seed: { type: 'number', default: 100 },
      noise: { type: 'number', default: 0.1 },
    },
    USAGE,
  );
  const name = flags.env;
  if (name !== 'catch' && name !== 'throw')
    throw new UsageError('--env must be catch or throw', USAGE);
  if (typeof flags.out !== 'string') throw new UsageError('--out is required', USAGE);
  const episodes = flags.episodes as number;
  const seed = flags.seed as number;
  const noise = flags.noise as number;
  if (!Number.isInteger(episodes) || episodes < 1)
    throw new UsageError(`--episodes must be a positive integer, got ${episodes}`, USAGE);
  if (!(noise >= 0)) throw new UsageError(`--noise must be >= 0, got ${noise}`, USAGE);

  const env = createEnv(name as EnvName);
  const policy = createReferencePolicies()[name as EnvName];
  const d = env.obsSize;
  const k = env.actionSize;
  const noiseRng = mulberry32(seed + 1);
  const cols = {
    obs: [] as number[],
    action: [] as number[],
    reward: [] as number[],
    nextObs: [] as number[],
    terminated: [] as number[],
    truncated: [] as number[],
    refAction: [] as number[],
  };
  let caught = 0;
  let relErrSum = 0;
  const started = performance.now();
  for (let e = 0; e < episodes; e++) {
    let obs = env.reset({ seed: seed * 100_003 + e }).obs;
    const sigma = e % 2 === 1 ? noise : 0;
    for (let t = 0; t < 1000; t++) {
      const label = policy.actSync(obs, 1);
      const action = new Float32Array(k);
      for (let j = 0; j < k; j++)
        action[j] = Math.max(
          -1,
          Math.min(1, label[j] + (sigma > 0 ? sigma * normal(noiseRng) : 0)),
        );
      const r = env.step(action);
      cols.obs.push(...obs);
      cols.action.push(...action);
      cols.reward.push(r.reward);
      cols.nextObs.push(...r.obs);
      cols.terminated.push(r.terminated ? 1 : 0);
      cols.truncated.push(r.truncated ? 1 : 0);
      cols.refAction.push(...label);
      obs = r.obs;
      if (r.terminated || r.truncated) {
        if (r.info.caught === true) caught++;
        if (typeof r.info.relativeVelocityError === 'number')
          relErrSum += r.info.relativeVelocityError;
        break;
      }
    }
  }
  const transitions = cols.reward.length;
  const header = {
    format: 'cascade-reference-dataset/1',
    env: name,
    policy: policy.name,
    episodes,
    seed,
    noise,
    transitions,
    obsSize: d,
    actionSize: k,
    arrays: ['obs', 'action', 'reward', 'next_obs', 'terminated', 'truncated', 'reference_action'],
    seconds: Math.round((performance.now() - started) / 100) / 10,
    ...(name === 'catch'
      ? { successRate: caught / episodes }
      : { meanRelativeVelocityError: relErrSum / episodes }),
  };
  const floats = Float32Array.from([
    ...cols.obs,
    ...cols.action,
    ...cols.reward,
    ...cols.nextObs,
    ...cols.terminated,
    ...cols.truncated,
    ...cols.refAction,
  ]);
  writeDatasetFile(flags.out as string, header, floats);
  process.stderr.write(`${JSON.stringify(header)}\n`);
  return 0;
}

try {
  process.exitCode = main(process.argv.slice(2));
} catch (err) {
  if (err instanceof UsageError) {
    process.stderr.write(`referenceDataset: ${err.message}\n\n${err.usage}\n`);
    process.exitCode = 2;
  } else throw err;
}
