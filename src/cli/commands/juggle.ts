// `cli juggle PATTERN... [--each S] [--seconds S] [--wind A] [--controller learned|reference]
// [--noise S] [--seed N] [--json]`: runs the physics juggler headless, with the human execution
// noise unless told otherwise, and prints the verdict (docs/design.md, docs/feasibility.md).
// Exit 0 when every ball stayed up, 1 when it dropped, the notation is invalid, the pattern is not
// possible in this body, no learned policy could be loaded or one failed while juggling (the
// reference controller then finished its role: policyNotices); 2 for bad arguments.
import { parseArgs, UsageError } from '../../args/args';
import { printJsonLine } from '../terminalText';
import { generatePatterns, parseSiteswap, renderIssues } from '../../siteswap/index';
import { checkSessionOptions, noiseWords, USER_DEFAULT_NOISE_SCALE } from '../../control/index';
import {
  CONTROLLER_FLAG,
  controllerPolicies,
  NOISE_FLAGS,
  optionProblemAsFlags,
  SESSION_FLAGS,
  type ControllerName,
} from '../controllerArgs';
import { MAX_GRID_SIDE } from '../../control/tempoMap';
import { runTempoGrid, type CliJuggleRequest } from './tempoGrid';
import {
  judgeJuggle,
  lastReason,
  notationVerdict,
  sustainedAsAsked,
  type JuggleReport,
} from '../../control/verdictRun';

/** The shortest juggle: one control step, s. */
const MIN_SECONDS = 0.01;
/** The longest juggle: ten simulated hours, s. */
const MAX_SECONDS = 36_000;
/** The sparsest sample of a sweep: every 100000th pattern. */
const MAX_SWEEP_EVERY = 100_000;
/** A tempo grid's list of hand periods or dwell ratios. */
const GRID_LIST = { type: 'numbers', maxCount: MAX_GRID_SIDE } as const;

const USAGE = `usage: npm run -s cli -- juggle PATTERN... [options]

Juggles the pattern(s) with the physics body, headless and faster than real time, and judges it.
Several patterns: each is juggled for --each seconds, switching with transition throws (balls are
tossed in or put away when the count changes).
  --seconds S        total simulated seconds (default 30, or --each x patterns)
  --each S           seconds per pattern when there are several (default 10)
  --wind A           horizontal wind on airborne balls, m/s² (+ = the juggler's left; default 0)
  --no-wind-aim      do not aim throws into the wind (the catch alone copes, as in the thesis)
  --controller C     learned (default; the ONNX policies in policies/) or reference (scripted)
  --period S         hand period, s (default 0.5, thesis Table 1)
  --dwell R          dwell ratio (default 0.7)
  --noise SCALE      execution noise at the release, as a multiple of the human default
                     (docs/feasibility.md): default ${USER_DEFAULT_NOISE_SCALE} (human), 0 the perfect machine (no
                     noise), up to 10; sweeps and grids too (measure the policies with --noise 0)
  --seed N           seed of the execution noise (default 0; only matters with --noise > 0):
                     the same seed gives the same run bit for bit
  --policies DIR     where catch.onnx/throw.onnx and their .json live (default policies)
  --sweep-max-throw H, --sweep-max-period P
                     instead of PATTERN...: every async pattern (generator, rotations
                     de-duplicated) with max throw <= H and period <= P, each for --seconds;
                     one JSON line per pattern, then a summary line {"sweep":...}
  --sweep-every N    only every N-th pattern of the sweep, in generator order (a sample)
  --sweep-offset K   with --sweep-every N: start at the K-th pattern (0 <= K < N), so N
                     processes with offsets 0..N-1 cover the whole sweep between them
  --grid-periods LIST, --grid-dwells LIST
                     every PATTERN at every hand period x dwell ratio of the lists (comma-
                     separated), each alone for --seconds; one JSON line per cell (with
                     withinReach: every release speed within the body's reach), then a summary
                     {"grid":...}: how many cells within reach were sustained
  --json             one JSON object per line on stdout, nothing else there
A policy that fails while juggling (throws, NaN, wrong size) is replaced by the reference controller
for its role; the report says so (policyNotices) and the exit status is 1.
Exit status: 0 sustained, 1 dropped / invalid / not possible in this body / no policy / a policy
failed, 2 bad arguments.`;

/**
 * "(learned controller; human noise ×1, seed 0)", and what took over from the controller:
 * "(learned controller; human noise ×1, seed 0; the reference controller took over ...)".
 */
function controllerText(r: JuggleReport): string {
  const replaced = r.policyNotices.map(
    (n) => `the reference controller took over the ${n.role} at ${n.timeS.toFixed(2)} s`,
  );
  const noise = noiseWords(r.noiseScale, r.seed);
  return `(${[`${r.controller} controller`, noise, ...replaced].join('; ')})`;
}

function humanReport(r: JuggleReport): string {
  const lines = [
    `${r.patterns.join(' -> ')}: ${r.verdict.toUpperCase()} ${controllerText(r)}`,
    ...r.reasons.map((x) => `  - ${x}`),
  ];
  if (r.simSeconds > 0)
    lines.push(
      `  ${r.simSeconds.toFixed(1)} s simulated in ${r.wallSeconds.toFixed(2)} s (${r.realtimeFactor.toFixed(0)}x real time); throw velocity error mean ${(100 * r.throwVelocityError.mean).toFixed(1)} % max ${(100 * r.throwVelocityError.max).toFixed(1)} % (aimed from the release point: mean ${(100 * r.throwAimedError.mean).toFixed(1)} %); catch height error mean ${(100 * r.catchHeightError.mean).toFixed(1)} cm max ${(100 * r.catchHeightError.max).toFixed(1)} cm`,
    );
  return lines.join('\n');
}

export async function run(argv: string[]): Promise<number> {
  const { flags, positional } = parseArgs(
    argv,
    {
      seconds: { type: 'number', min: MIN_SECONDS, max: MAX_SECONDS, unit: 's' },
      each: { type: 'number', min: MIN_SECONDS, max: MAX_SECONDS, unit: 's', default: 10 },
      controller: CONTROLLER_FLAG,
      ...SESSION_FLAGS,
      ...NOISE_FLAGS,
      policies: { type: 'string', default: 'policies' },
      json: { type: 'boolean', default: false },
      'no-wind-aim': { type: 'boolean', default: false },
      'sweep-max-throw': { type: 'number', integer: true, min: 1, max: 15 },
      'sweep-max-period': { type: 'number', integer: true, min: 1, max: 6 },
      'sweep-every': { type: 'number', integer: true, min: 1, max: MAX_SWEEP_EVERY },
      'sweep-offset': { type: 'number', integer: true, min: 0, max: MAX_SWEEP_EVERY - 1 },
      'grid-periods': {
        ...GRID_LIST,
        min: SESSION_FLAGS.period.min,
        max: SESSION_FLAGS.period.max,
        unit: 's',
      },
      'grid-dwells': { ...GRID_LIST, min: SESSION_FLAGS.dwell.min, max: SESSION_FLAGS.dwell.max },
      help: { type: 'boolean', default: false },
    },
    USAGE,
  );
  if (flags.help) {
    process.stdout.write(USAGE + '\n');
    return 0;
  }
  const sweep = flags['sweep-max-throw'] !== undefined || flags['sweep-max-period'] !== undefined;
  for (const name of ['sweep-every', 'sweep-offset'])
    if (!sweep && flags[name] !== undefined)
      throw new UsageError(
        `--${name} samples a sweep: give --sweep-max-throw or --sweep-max-period too`,
        USAGE,
        `--${name}`,
      );
  if (sweep) {
    if (positional.length > 0) throw new UsageError('give patterns or a sweep, not both', USAGE);
    const h = Number(flags['sweep-max-throw'] ?? 9);
    const p = Number(flags['sweep-max-period'] ?? 5);
    const every = Number(flags['sweep-every'] ?? 1);
    const offset = Number(flags['sweep-offset'] ?? 0);
    if (offset >= every)
      throw new UsageError(
        `--sweep-offset must be a whole number from 0 to --sweep-every - 1 (${every - 1}), got ${offset}`,
        USAGE,
        '--sweep-offset',
      );
    let k = 0;
    for (let balls = 1; balls <= h; balls++)
      for (let period = 1; period <= p; period++)
        for (const g of generatePatterns({ balls, maxThrow: h, period }))
          if (k++ % every === offset) positional.push(g.text);
  }
  if (positional.length === 0) throw new UsageError('give at least one pattern', USAGE);
  const grid = flags['grid-periods'] !== undefined || flags['grid-dwells'] !== undefined;
  if (grid && sweep) throw new UsageError('give a sweep or a tempo grid, not both', USAGE);
  const periods = (flags['grid-periods'] as number[] | undefined) ?? [Number(flags.period)];
  const dwells = (flags['grid-dwells'] as number[] | undefined) ?? [Number(flags.dwell)];
  const controller = flags.controller as ControllerName;
  const each = Number(flags.each);
  const seconds =
    flags.seconds === undefined
      ? positional.length > 1
        ? each * positional.length
        : 30
      : Number(flags.seconds);
  if (seconds > MAX_SECONDS)
    throw new UsageError(
      `--each x patterns must be at most ${MAX_SECONDS} s, got ${each} s x ${positional.length}; give --seconds`,
      USAGE,
      '--each',
    );
  const json = Boolean(flags.json);

  // Notation first: an invalid pattern is reported with where, before any policy is loaded.
  for (const text of positional) {
    const r = parseSiteswap(text);
    if (!r.ok && !json) process.stderr.write(renderIssues(text, r.issues) + '\n');
  }

  const options = {
    handPeriodS: Number(flags.period),
    dwellRatio: Number(flags.dwell),
    windMps2: Number(flags.wind),
    aimIntoWind: !flags['no-wind-aim'],
    noiseScale: Number(flags.noise),
    seed: Number(flags.seed),
  };
  const badOptions = checkSessionOptions(options);
  if (badOptions) throw new UsageError(optionProblemAsFlags(badOptions), USAGE);
  const early = notationVerdict({ patterns: positional, controller, options });
  if (early) {
    if (json) printJsonLine(early);
    else process.stdout.write(humanReport(early) + '\n');
    return 1;
  }
  const loaded = await controllerPolicies(controller, String(flags.policies));
  if (!loaded.ok) {
    if (json)
      printJsonLine({
        patterns: positional,
        controller,
        verdict: 'no-policy',
        reasons: [loaded.message],
      });
    else process.stderr.write(`cascade juggle: ${loaded.message}\n`);
    return 1;
  }
  const request = {
    eachS: each,
    options,
    policies: loaded.policies,
    controller,
    nowMs: () => performance.now(),
  };
  if (sweep) return runSweep(positional, seconds, request, json);
  if (grid) return runTempoGrid(positional, periods, dwells, seconds, request, json);
  const report = await judgeJuggle({ ...request, patterns: positional, totalS: seconds });
  if (json) printJsonLine(report);
  else process.stdout.write(humanReport(report) + '\n');
  return sustainedAsAsked(report) ? 0 : 1;
}

/** Juggles each pattern alone for `seconds`; prints per-pattern lines and a summary. */
async function runSweep(
  patterns: string[],
  seconds: number,
  request: CliJuggleRequest,
  json: boolean,
): Promise<number> {
  const failures: { pattern: string; verdict: string; reason: string }[] = [];
  let sustained = 0;
  const t0 = performance.now();
  for (const pattern of patterns) {
    const r = await judgeJuggle({ ...request, patterns: [pattern], totalS: seconds });
    const ok = sustainedAsAsked(r);
    if (ok) sustained++;
    else failures.push({ pattern, verdict: r.verdict, reason: lastReason(r) });
    if (json) printJsonLine(r);
    else process.stdout.write(`${pattern}: ${r.verdict}${ok ? '' : ` - ${lastReason(r)}`}\n`);
  }
  const summary = {
    sweep: {
      patterns: patterns.length,
      seconds,
      controller: request.controller,
      noiseScale: request.options.noiseScale,
      seed: request.options.seed,
      sustained,
      fraction: patterns.length ? sustained / patterns.length : 0,
      wallSeconds: (performance.now() - t0) / 1000,
      failures,
    },
  };
  if (json) printJsonLine(summary);
  else
    process.stdout.write(
      `${sustained} of ${patterns.length} sustained ${seconds} s (${(100 * summary.sweep.fraction).toFixed(1)} %; ${noiseWords(request.options.noiseScale, request.options.seed)})\n`,
    );
  return failures.length === 0 ? 0 : 1;
}
