// `cli generate --balls B --max H --period P [--ground|--excited] [--json]`: lists vanilla async
// siteswaps, one rotation per pattern by default (see src/siteswap/generate.ts for the meaning).
import { parseArgs, UsageError } from '../../args/args';
import { printJsonLine } from '../terminalText';
import { parseSiteswap, searchPatterns } from '../../siteswap/index';

const USAGE = `usage: npm run -s cli -- generate --balls B --max H --period P [--ground|--excited] [--json]

Lists every vanilla async siteswap with B balls, throws up to H, and exactly P throws.
  --ground               only patterns with a ground-state rotation (shown as that rotation)
  --excited              only patterns with no ground-state rotation
  --distinct-rotations   list 441, 414 and 144 separately (each judged as written)
  --include-repeats      keep sequences that repeat a shorter one (33 for period 2)
  --limit N              stop after N patterns (0: none; at most 1000000000)
  --budget-s S           stop searching after S seconds (default 60, 0.01 to 86400), saying so on
                         stderr
  --json                 one JSON object per pattern on stdout; when there is none, one
                         {"empty": {...}} object saying so (exit 0 either way)
Limits: B and H in 0..35, P in 1..64.`;

/** Seconds a listing may search before it stops and says so. */
const DEFAULT_BUDGET_S = 60;

/** The longest listing --limit asks for. */
const MAX_LIMIT = 1_000_000_000;

/** A flag without a default that must be given. */
function required(value: unknown, name: string): number {
  if (value === undefined) throw new UsageError(`--${name} is required`, USAGE, `--${name}`);
  return value as number;
}

export async function run(argv: string[]): Promise<number> {
  const { flags, positional } = parseArgs(
    argv,
    {
      balls: { type: 'number', integer: true, min: 0, max: 35 },
      max: { type: 'number', integer: true, min: 0, max: 35 },
      period: { type: 'number', integer: true, min: 1, max: 64 },
      ground: { type: 'boolean' },
      excited: { type: 'boolean' },
      'distinct-rotations': { type: 'boolean' },
      'include-repeats': { type: 'boolean' },
      limit: { type: 'number', integer: true, min: 0, max: MAX_LIMIT },
      'budget-s': { type: 'number', min: 0.01, max: 86_400, unit: 's', default: DEFAULT_BUDGET_S },
      json: { type: 'boolean' },
      help: { type: 'boolean' },
    },
    USAGE,
  );
  if (flags.help) {
    process.stdout.write(USAGE + '\n');
    return 0;
  }
  if (positional.length > 0) throw new UsageError(`unexpected argument "${positional[0]}"`, USAGE);
  const balls = required(flags.balls, 'balls');
  const maxThrow = required(flags.max, 'max');
  const period = required(flags.period, 'period');
  const limit = flags.limit as number | undefined;
  const budgetS = flags['budget-s'] as number;
  if (flags.ground && flags.excited)
    throw new UsageError('--ground and --excited exclude each other', USAGE);
  const filter = flags.ground ? 'ground' : flags.excited ? 'excited' : 'all';

  // Streamed: a large listing prints as it is found instead of building up in memory.
  const startMs = performance.now();
  const { count, nodes, stopped } = searchPatterns(
    {
      balls,
      maxThrow,
      period,
      filter,
      distinctRotations: Boolean(flags['distinct-rotations']),
      includeRepeats: flags['include-repeats'] ? true : undefined,
      limit,
      deadline: { nowMs: () => performance.now(), atMs: startMs + budgetS * 1000 },
    },
    (p) => {
      const parsed = parseSiteswap(p.text);
      const state = parsed.ok ? parsed.value.state : null;
      if (flags.json)
        printJsonLine({
          pattern: p.text,
          balls,
          period,
          maxThrow: Math.max(...p.values),
          ground: p.ground,
          state,
        });
      else process.stdout.write(`${p.text}${p.ground ? '' : `  (excited, state ${state})`}\n`);
      // The reader went away (`| head`): stop searching; main.ts ends the process quietly.
      return process.stdout.writable;
    },
  );
  if (!process.stdout.writable) return 0;
  const described = `${filter === 'all' ? '' : filter + ' '}pattern${count === 1 ? '' : 's'} with ${balls} balls, max throw ${maxThrow}, period ${period}`;
  // Why there is none, when the arguments alone say so.
  const hint =
    limit === 0
      ? '--limit 0 lists none'
      : balls > maxThrow
        ? `throws up to ${maxThrow} cannot keep ${balls} balls up, as the throws average the number of balls: raise --max`
        : null;
  // --json always prints something: an empty listing is one object that says so.
  if (count === 0 && flags.json)
    printJsonLine({
      empty: {
        balls,
        maxThrow,
        period,
        filter,
        stoppedAfterS: stopped === 'time' ? budgetS : null,
        message:
          stopped === 'time'
            ? `no pattern found in ${budgetS} s (${nodes} search nodes); raise --budget-s to search longer`
            : `no ${described}${hint ? `: ${hint}` : ''}`,
      },
    });
  if (stopped === 'time')
    process.stderr.write(
      `stopped after ${budgetS} s (${nodes} search nodes), the listing incomplete: ${count} pattern${count === 1 ? '' : 's'} found so far; raise --budget-s to search longer\n`,
    );
  // The count goes to stderr so that the listing on stdout pipes as it is, one pattern a line.
  else if (!flags.json)
    process.stderr.write(`${count} ${described}${count === 0 && hint ? `: ${hint}` : ''}\n`);
  return 0;
}
