// `npm run -s cli -- evaluate catch|throw [--episodes N] [--seed S] [--json] [--write]`: runs the
// exported ONNX policy through onnxruntime-web on fresh episodes of the env's task distribution
// and reports success and errors (issue 4). `--write` stores the result in policies/<task>.json.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { createEnv, currentEnvSpec, type EnvName } from '../../env';
import type { Env } from '../../env/types';
import { PolicyLoadError, type OnnxPolicy } from '../../control/onnxPolicy';
import { createLearnedPolicy } from '../../control/policyLoader';
import { createReferencePolicies } from '../../control/reference';
import type { Policy } from '../../control/policy';
import { parseArgs, UsageError } from '../../args/args';
import { printJsonLine } from '../terminalText';
import { CONTROLLER_FLAG, type ControllerName } from '../controllerArgs';
import { reportFailure } from '../errorObject';

const USAGE = `usage: npm run -s cli -- evaluate catch|throw [--episodes N] [--seed S] [--json] [--write]

Runs policies/<task>.onnx (onnxruntime-web) on N fresh episodes of the env's task distribution.
  --controller C    learned (default: the ONNX policy) or reference (the scripted baseline)
  --episodes N      episodes (default 500, at most 100000)
  --seed S          seed of the episodes, 0 to 4294967295 (default 7919; training uses seeds
                    0-99, so these are fresh)
  --policy-dir DIR  where <task>.onnx and <task>.json are (default policies)
  --batch B         envs run side by side, one policy query per step for all (default 50, at
                    most 1000)
  --json            one JSON object on stdout
  --write           store the result as "evaluation" in <policy-dir>/<task>.json`;

/** Episodes are reset with seed S·EPISODE_SEED_STRIDE + i, far from the training seeds. */
const EPISODE_SEED_STRIDE = 100_003;
/** The most episodes one evaluation runs (the default 500 take seconds; this many, minutes). */
const MAX_EPISODES = 100_000;
/** The most envs side by side. */
const MAX_BATCH = 1000;
/** Upper bound on steps of one episode (catch: 150; throw: time left / 10 ms ≤ 60). */
const MAX_EPISODE_STEPS = 1000;

interface EpisodeOutcome {
  value: number;
  end: Record<string, number | boolean | string>;
}

/** Runs `episodes` episodes, `batch` envs at a time, querying the policy once per step for all. */
async function runEpisodes(
  task: EnvName,
  policy: Policy,
  episodes: number,
  seed: number,
  batchSize: number,
): Promise<EpisodeOutcome[]> {
  const outcomes: EpisodeOutcome[] = [];
  const envs: Env[] = Array.from({ length: Math.min(batchSize, episodes) }, () => createEnv(task));
  for (let first = 0; first < episodes; first += envs.length) {
    const count = Math.min(envs.length, episodes - first);
    const obs = new Float32Array(count * policy.obsSize);
    const values: number[] = [];
    const done = new Array<boolean>(count).fill(false);
    for (let i = 0; i < count; i++) {
      const r = envs[i].reset({ seed: seed * EPISODE_SEED_STRIDE + first + i });
      obs.set(r.obs, i * policy.obsSize);
      values.push(Number(r.info.value));
    }
    const ends: Record<string, number | boolean | string>[] = new Array(count);
    for (let t = 0; t < MAX_EPISODE_STEPS && done.includes(false); t++) {
      const actions = await policy.act(obs, count);
      for (let i = 0; i < count; i++) {
        if (done[i]) continue;
        const a = actions.subarray(i * policy.actionSize, (i + 1) * policy.actionSize);
        const r = envs[i].step(a);
        obs.set(r.obs, i * policy.obsSize);
        if (r.terminated || r.truncated) {
          done[i] = true;
          ends[i] = { ...r.info, truncated: r.truncated };
        }
      }
    }
    for (let i = 0; i < count; i++)
      outcomes.push({ value: values[i], end: ends[i] ?? { unfinished: true } });
  }
  return outcomes;
}

function meanMax(xs: number[]): { mean: number; max: number } {
  if (xs.length === 0) return { mean: NaN, max: NaN };
  let sum = 0;
  let max = -Infinity;
  for (const x of xs) {
    sum += x;
    if (x > max) max = x;
  }
  return { mean: round(sum / xs.length), max: round(max) };
}

function round(x: number): number {
  return Math.round(x * 1e5) / 1e5;
}

function summariseCatch(outcomes: EpisodeOutcome[]): Record<string, unknown> {
  const caught = outcomes.filter((o) => o.end.caught === true);
  const byValue: Record<string, { episodes: number; successRate: number }> = {};
  for (const o of outcomes) {
    const k = String(o.value);
    byValue[k] ??= { episodes: 0, successRate: 0 };
    byValue[k].episodes++;
    if (o.end.caught === true) byValue[k].successRate++;
  }
  for (const v of Object.values(byValue)) v.successRate = round(v.successRate / v.episodes);
  return {
    successRate: round(caught.length / outcomes.length),
    catchHeightError: meanMax(caught.map((o) => Number(o.end.catchHeightErrorM))),
    missed: outcomes.filter((o) => o.end.missed === true).length,
    truncated: outcomes.filter((o) => o.end.truncated === true).length,
    faults: outcomes.filter((o) => typeof o.end.fault === 'string').length,
    byValue,
  };
}

/** Mean and max of one end-of-episode error, overall and per throw value. */
function errorByValue(outcomes: EpisodeOutcome[], key: string): Record<string, unknown> {
  const errs = outcomes.map((o) => Number(o.end[key] ?? NaN));
  const byValue: Record<string, { mean: number; max: number; episodes: number }> = {};
  const groups = new Map<number, number[]>();
  outcomes.forEach((o, i) => {
    const g = groups.get(o.value) ?? [];
    g.push(errs[i]);
    groups.set(o.value, g);
  });
  for (const v of [...groups.keys()].sort((a, b) => a - b))
    byValue[String(v)] = { ...meanMax(groups.get(v)!), episodes: groups.get(v)!.length };
  return { ...meanMax(errs), byValue };
}

function summariseThrow(outcomes: EpisodeOutcome[]): Record<string, unknown> {
  return {
    relativeVelocityError: errorByValue(outcomes, 'relativeVelocityError'),
    // Against the velocity that lands on the catch point from the actual release point.
    aimedVelocityError: errorByValue(outcomes, 'aimedVelocityError'),
    // By how much the ball misses the catch point at the catch time, m (‖v_aim − v‖ · T).
    landingMissM: errorByValue(outcomes, 'landingMissM'),
    positionErrorM: meanMax(outcomes.map((o) => Number(o.end.positionErrorM ?? NaN))),
    faults: outcomes.filter((o) => typeof o.end.fault === 'string').length,
  };
}

export async function run(argv: string[]): Promise<number> {
  const { flags, positional } = parseArgs(
    argv,
    {
      episodes: { type: 'number', integer: true, min: 1, max: MAX_EPISODES, default: 500 },
      seed: { type: 'number', integer: true, min: 0, max: 0xffffffff, default: 7919 },
      'policy-dir': { type: 'string', default: 'policies' },
      batch: { type: 'number', integer: true, min: 1, max: MAX_BATCH, default: 50 },
      json: { type: 'boolean' },
      write: { type: 'boolean' },
      controller: CONTROLLER_FLAG,
      help: { type: 'boolean' },
    },
    USAGE,
  );
  if (flags.help) {
    process.stdout.write(USAGE + '\n');
    return 0;
  }
  const task = positional[0];
  if (positional.length !== 1 || (task !== 'catch' && task !== 'throw'))
    throw new UsageError(
      positional.length === 0
        ? 'which policy? give catch or throw'
        : `expected one of catch, throw; got ${positional.map((p) => JSON.stringify(p)).join(' ')}`,
      USAGE,
    );
  const episodes = flags.episodes as number;
  const seed = flags.seed as number;
  const batch = flags.batch as number;
  const controller = flags.controller as ControllerName;
  const json = Boolean(flags.json);
  if (controller === 'reference') {
    if (flags.write)
      throw new UsageError('--write stores learned-policy results only', USAGE, '--write');
    const reference = createReferencePolicies()[task];
    const outcomes = await runEpisodes(task, reference, episodes, seed, batch);
    const result = {
      policy: reference.name,
      episodes,
      seed,
      ...(task === 'catch' ? summariseCatch(outcomes) : summariseThrow(outcomes)),
    };
    if (flags.json) printJsonLine(result);
    else process.stdout.write(JSON.stringify(result, null, 2) + '\n');
    return 0;
  }

  const dir = resolve(flags['policy-dir'] as string);
  const modelPath = join(dir, `${task}.onnx`);
  const metaPath = join(dir, `${task}.json`);
  for (const p of [modelPath, metaPath])
    if (!existsSync(p)) {
      reportFailure(
        'evaluate',
        json,
        'no-policy',
        `${p} not found (train and export it: docs/training.md)`,
      );
      return 1;
    }
  // There, but perhaps not readable (a folder, no permission): the OS's reason, not a stack trace.
  const readOrSay = (path: string): Buffer | null => {
    try {
      return readFileSync(path);
    } catch (err) {
      reportFailure(
        'evaluate',
        json,
        'unreadable',
        `${path} cannot be read (${(err as Error).message})`,
      );
      return null;
    }
  };
  const modelFile = readOrSay(modelPath);
  const metaFile = modelFile && readOrSay(metaPath);
  if (!modelFile || !metaFile) return 1;
  const modelBytes = new Uint8Array(modelFile);
  const metaText = metaFile.toString('utf8');
  let metadata: Record<string, unknown>;
  try {
    metadata = JSON.parse(metaText) as Record<string, unknown>;
  } catch (err) {
    reportFailure(
      'evaluate',
      json,
      'policy-refused',
      `${metaPath} is not valid JSON: ${(err as Error).message}`,
    );
    return 1;
  }
  const spec = currentEnvSpec();
  let policy: OnnxPolicy;
  try {
    policy = await createLearnedPolicy({
      role: task,
      modelBytes,
      metadata,
      envSpecHash: spec.sha256,
    });
  } catch (err) {
    if (err instanceof PolicyLoadError) {
      reportFailure(
        'evaluate',
        json,
        'policy-refused',
        `${modelPath} could not be used: ${err.message}`,
      );
      return 1;
    }
    throw err;
  }

  const started = performance.now();
  const outcomes = await runEpisodes(task, policy, episodes, seed, batch);
  const wallSeconds = (performance.now() - started) / 1000;
  const result = {
    policy: `${flags['policy-dir']}/${task}.onnx`,
    episodes,
    seed,
    ...(task === 'catch' ? summariseCatch(outcomes) : summariseThrow(outcomes)),
    envSpecHash: spec.sha256,
    wallSeconds: Math.round(wallSeconds * 10) / 10,
  };
  await policy.dispose();

  if (flags.write) {
    metadata.evaluation = {
      ...result,
      command: `npm run -s cli -- evaluate ${task} --episodes ${episodes} --seed ${seed} --json`,
    };
    writeFileSync(metaPath, JSON.stringify(metadata, null, 2) + '\n');
  }
  if (flags.json) printJsonLine(result);
  else process.stdout.write(JSON.stringify(result, null, 2) + '\n');
  return 0;
}
