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
  --limit N              stop after N patterns (0: none)
  --budget-s S           stop searching after S seconds (default 60), saying so on stderr
  --json                 one JSON object per pattern on stdout
Limits: B and H in 0..35, P in 1..64.`;

/** Seconds a listing may search before it stops and says so. */
const DEFAULT_BUDGET_S = 60;

function wholeFlag(value: unknown, name: string, lo: number, hi: number): number {
  if (value === undefined) throw new UsageError(`--${name} is required`, USAGE);
  const n = value as number;
  if (!Number.isInteger(n) || n < lo || n > hi)
    throw new UsageError(`--${name} needs a whole number in ${lo}..${hi}, got ${n}`, USAGE);
  return n;
}

export async function run(argv: string[]): Promise<number> {
  const { flags, positional } = parseArgs(
    argv,
    {
      balls: { type: 'number' },
      max: { type: 'number' },
      period: { type: 'number' },
      ground: { type: 'boolean' },
      excited: { type: 'boolean' },
      'distinct-rotations': { type: 'boolean' },
      'include-repeats': { type: 'boolean' },
      limit: { type: 'number' },
      'budget-s': { type: 'number' },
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
  const balls = wholeFlag(flags.balls, 'balls', 0, 35);
  const maxThrow = wholeFlag(flags.max, 'max', 0, 35);
  const period = wholeFlag(flags.period, 'period', 1, 64);
  const limit =
    flags.limit === undefined
      ? undefined
      : wholeFlag(flags.limit, 'limit', 0, Number.MAX_SAFE_INTEGER);
  const budgetS =
    flags['budget-s'] === undefined ? DEFAULT_BUDGET_S : (flags['budget-s'] as number);
  if (!(Number.isFinite(budgetS) && budgetS > 0))
    throw new UsageError(`--budget-s needs a positive number of seconds, got ${budgetS}`, USAGE);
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
  if (stopped === 'time')
    process.stderr.write(
      `stopped after ${budgetS} s (${nodes} search nodes), the listing incomplete: ${count} pattern${count === 1 ? '' : 's'} found so far; raise --budget-s to search longer\n`,
    );
  // The count goes to stderr so that the listing on stdout pipes as it is, one pattern a line.
  else if (!flags.json)
    process.stderr.write(
      `${count} ${filter === 'all' ? '' : filter + ' '}pattern${count === 1 ? '' : 's'} with ${balls} balls, max throw ${maxThrow}, period ${period}\n`,
    );
  return 0;
}
