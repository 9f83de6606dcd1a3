// `juggle PATTERN... --grid-periods LIST --grid-dwells LIST`: every pattern at every hand period
// and dwell ratio of the grid, alone for --seconds, and how many of the cells the body can reach
// (every throw's release speed within BODY_REACH_MPS) were sustained. The tempo coverage check of
// the learned policies (docs/RESULTS.md, "Tempo coverage"); like every juggle it has the human
// execution noise unless given --noise 0, which measures the policies alone.
import { parseDecimal } from '../../args/args';
import { printJsonLine } from '../terminalText';
import { parseSiteswap } from '../../siteswap/index';
import { BODY_REACH_MPS } from '../../control/director/targets';
import {
  judgeJuggle,
  lastReason,
  speedChecks,
  sustainedAsAsked,
  type JuggleRequest,
} from '../../control/verdictRun';
import { noiseWords } from '../../control/index';
import type { SessionOptions } from '../../control/session';
import { defaultJugglerDef } from '../../sim/index';

/** A sweep's or grid's juggle, its execution noise always given (the summaries say which). */
export type CliJuggleRequest = Omit<JuggleRequest, 'patterns' | 'totalS'> & {
  options: SessionOptions & { noiseScale: number; seed: number };
};

export interface GridCell {
  pattern: string;
  handPeriodS: number;
  dwellRatio: number;
  /** Every throw of the pattern needs a release speed within the body's measured reach. */
  withinReach: boolean;
  verdict: string;
  /** Sustained with the policies asked for (none handed to the reference controller). */
  sustained: boolean;
  drops: number;
  /** The verdict's last reason (the first drop, when dropped; a policy replaced, if one was). */
  reason: string;
}

/**
 * Parses "0.35,0.45" into numbers; null when any entry is not a decimal number. (The commands'
 * own lists are read by the argument parser, type 'numbers', which also checks their ranges.)
 */
export function parseGridList(text: string): number[] | null {
  const xs = text.split(',').map((s) => parseDecimal(s.trim()));
  return xs.every((x) => x !== null) ? xs : null;
}

export async function runTempoGrid(
  patterns: string[],
  periods: number[],
  dwells: number[],
  seconds: number,
  request: CliJuggleRequest,
  json: boolean,
): Promise<number> {
  const def = defaultJugglerDef();
  const cells: GridCell[] = [];
  const t0 = performance.now();
  for (const pattern of patterns) {
    const parsed = parseSiteswap(pattern);
    for (const handPeriodS of periods)
      for (const dwellRatio of dwells) {
        const options = { ...request.options, handPeriodS, dwellRatio };
        const withinReach =
          parsed.ok &&
          speedChecks(parsed.value, options, def).every((c) => c.neededMps <= BODY_REACH_MPS);
        const r = await judgeJuggle({ ...request, options, patterns: [pattern], totalS: seconds });
        const cell = {
          pattern,
          handPeriodS,
          dwellRatio,
          withinReach,
          verdict: r.verdict,
          sustained: sustainedAsAsked(r),
          drops: r.drops,
          reason: lastReason(r),
        };
        cells.push(cell);
        if (json) printJsonLine({ ...r, withinReach });
        else
          process.stdout.write(
            `${pattern} period ${handPeriodS} dwell ${dwellRatio}: ${r.verdict}${withinReach ? '' : ' (beyond reach)'}\n`,
          );
      }
  }
  const reachable = cells.filter((c) => c.withinReach);
  const sustained = reachable.filter((c) => c.sustained);
  const summary = {
    grid: {
      cells: cells.length,
      withinReach: reachable.length,
      sustainedWithinReach: sustained.length,
      fraction: reachable.length ? sustained.length / reachable.length : 0,
      sustainedBeyondReach: cells.filter((c) => !c.withinReach && c.sustained).length,
      seconds,
      controller: request.controller,
      noiseScale: request.options.noiseScale,
      seed: request.options.seed,
      wallSeconds: (performance.now() - t0) / 1000,
      failures: reachable.filter((c) => !c.sustained),
    },
  };
  if (json) printJsonLine(summary);
  else
    process.stdout.write(
      `${sustained.length} of ${reachable.length} cells within reach sustained ${seconds} s (${(100 * summary.grid.fraction).toFixed(1)} %; ${noiseWords(request.options.noiseScale, request.options.seed)})\n`,
    );
  return summary.grid.failures.length === 0 ? 0 : 1;
}
