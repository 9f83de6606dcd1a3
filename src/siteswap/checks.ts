// Semantic checks on a laid-out pattern: odd throws in sync pairs, the average theorem, and landings
// per beat and hand (each hand must catch exactly as many balls as it throws on each beat).
import type { Layout, ThrowEvent } from './layout';
import { makeIssue } from './messages';
import type { Hand, SiteswapIssue } from './types';

/** Throw values summed over one period (the numerator of the average theorem). */
export function valueSum(layout: Layout): number {
  let sum = 0;
  for (const e of layout.events) if (e.beat < layout.period) sum += e.value;
  return sum;
}

export function checkSyncOdd(layout: Layout): SiteswapIssue[] {
  if (!layout.pureSync) return [];
  const issues: SiteswapIssue[] = [];
  const seen = new Set<number>();
  for (const e of layout.events) {
    // A `*` copy repeats the same written throw: report it once.
    if (e.value % 2 === 0 || seen.has(e.node.start)) continue;
    seen.add(e.node.start);
    issues.push(
      makeIssue('sync-odd-throw', e.node.start, e.node.end, {
        value: e.value,
        beat: e.beat,
        landBeat: e.beat + e.value,
      }),
    );
  }
  return issues;
}

export function checkAverage(layout: Layout, start: number, end: number): SiteswapIssue[] {
  const sum = valueSum(layout);
  if (layout.period === 0 || sum % layout.period === 0) return [];
  const average = Number((sum / layout.period).toFixed(2));
  return [makeIssue('average-not-integer', start, end, { average, sum, period: layout.period })];
}

/** The throws landing in each slot (beat * 2 + hand) of the cycle. */
function landingsBySlot(events: ThrowEvent[], cycle: number): ThrowEvent[][] {
  const lists: ThrowEvent[][] = new Array(2 * cycle);
  for (let k = 0; k < 2 * cycle; k++) lists[k] = [];
  for (const e of events) if (e.value > 0) lists[2 * ((e.beat + e.value) % cycle) + e.dest].push(e);
  return lists;
}

/** Keeps, per distinct code and span, the issue of lowest rank (earliest beat). */
function offer(
  best: Map<string, { rank: number; issue: SiteswapIssue }>,
  rank: number,
  issue: SiteswapIssue,
): void {
  const key = `${issue.code}:${issue.start}:${issue.end}`;
  const held = best.get(key);
  if (!held || rank < held.rank) best.set(key, { rank, issue });
}

/**
 * Counts, for every beat and hand of the cycle, balls thrown there and balls landing there.
 * A mismatch is a collision (too many land) or a missing ball (too few land). One issue per
 * distinct span: an odd async pattern's second pass repeats the first with hands swapped, so the
 * earliest occurrence is kept. Collision beats are absolute: the first beat where the colliding
 * throws meet, counting beat 0 as the first throw written (432: beat 4).
 */
export function checkLandings(layout: Layout, input: string): SiteswapIssue[] {
  const { cycle, events } = layout;
  if (cycle === 0) return [];
  // Counts per slot (beat * 2 + hand); the colliding throws are gathered only for bad slots.
  const thrown = new Int32Array(2 * cycle);
  const landed = new Int32Array(2 * cycle);
  for (const e of events) {
    if (e.value === 0) continue;
    thrown[2 * e.beat + e.hand]++;
    landed[2 * ((e.beat + e.value) % cycle) + e.dest]++;
  }
  const best = new Map<string, { rank: number; issue: SiteswapIssue }>();
  let landingLists: ThrowEvent[][] | null = null; // built on the first collision
  for (let slot = 0; slot < 2 * cycle; slot++) {
    const n = thrown[slot];
    const landing = landed[slot];
    if (landing === n) continue;
    const beat = slot >> 1;
    const hand = (slot & 1) as Hand;
    const group = layout.groups[beat][hand];
    if (landing > n) {
      if (!landingLists) landingLists = landingsBySlot(events, cycle);
      const land = landingLists[slot];
      const spans = land
        .map((e) => ({ start: e.node.start, end: e.node.end, value: e.value, fromBeat: e.beat }))
        .sort((a, b) => a.start - b.start);
      const meet = land.reduce((m, e) => Math.max(m, e.beat + e.value), 0);
      offer(
        best,
        meet,
        makeIssue('landing-collision', spans[0].start, spans[spans.length - 1].end, {
          beat: meet,
          hand,
          landing,
          thrown: n,
          reason: group ? 'too-many' : 'no-throw',
          throws: spans,
        }),
      );
    } else if (group) {
      offer(
        best,
        beat,
        makeIssue('landing-missing', group.start, group.end, {
          beat,
          hand,
          landing,
          thrown: n,
          written: input.slice(group.start, group.end).replace(/\s+/g, ''),
        }),
      );
    }
  }
  return [...best.values()].map((b) => b.issue);
}
