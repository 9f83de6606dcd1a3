// When the finder finds nothing: which one filter, relaxed alone, would find patterns. Each
// relaxation is searched for a single result within a node budget, so the hint costs little more
// than the empty search itself. The words name the finder form's fields (src/ui/workbench/).
import { FINDER_LIMITS, findPatterns, finderQueryProblem, type FinderQuery } from './finder';

/** Search nodes each relaxed query may take (one finds its first pattern well within this). */
export const HINT_NODES = 200_000;

export interface FinderRelaxation {
  /** The query field changed. */
  field: 'include' | 'exclude' | 'primeOnly' | 'filter' | 'maxThrow' | 'period' | 'balls';
  /** What to do, in the form's words: "empty “Must contain” (55)", "Period 4". */
  words: string;
}

function finds(q: FinderQuery, maxNodes: number): boolean {
  if (finderQueryProblem(q)) return false;
  return findPatterns({ ...q, limit: 1, maxNodes }, () => false).count > 0;
}

/** The single-filter changes that would find at least one pattern, in the form's order. */
export function finderRelaxations(q: FinderQuery, maxNodes = HINT_NODES): FinderRelaxation[] {
  const out: FinderRelaxation[] = [];
  const tryOne = (
    field: FinderRelaxation['field'],
    words: string,
    change: Partial<FinderQuery>,
  ) => {
    if (finds({ ...q, ...change }, maxNodes)) {
      out.push({ field, words });
      return true;
    }
    return false;
  };
  const step = q.mode === 'sync' ? 2 : 1;
  for (const balls of [q.balls - 1, q.balls + 1])
    if (balls >= 1 && balls <= FINDER_LIMITS.balls && tryOne('balls', `Balls ${balls}`, { balls }))
      break;
  for (
    let maxThrow = q.maxThrow + 1;
    maxThrow <= Math.min(FINDER_LIMITS.maxThrow, q.maxThrow + 3);
    maxThrow++
  )
    if (tryOne('maxThrow', `Max throw ${maxThrow}`, { maxThrow })) break;
  for (const period of [q.period + step, q.period - step])
    if (
      period >= step &&
      period <= FINDER_LIMITS.period &&
      tryOne('period', `Period ${period}`, { period })
    )
      break;
  if (q.filter !== 'all') tryOne('filter', 'States: all', { filter: 'all' });
  if (q.primeOnly) tryOne('primeOnly', 'untick “Prime only”', { primeOnly: false });
  if (q.include.length > 0)
    tryOne('include', `empty “Must contain” (${q.include.join(' ')})`, { include: [] });
  if (q.exclude.length > 0)
    tryOne('exclude', `empty “Must not contain” (${q.exclude.join(' ')})`, { exclude: [] });
  return out;
}

/** The finder's sentence for an empty result, with the relaxations that would find some. */
export function emptyFinderSentence(relaxations: readonly FinderRelaxation[]): string {
  if (relaxations.length === 0)
    return 'No pattern matches these filters, and changing any one of them alone finds none either: relax two or more.';
  return `No pattern matches these filters. Any one of these would find some: ${relaxations
    .map((r) => r.words)
    .join('; ')}.`;
}
