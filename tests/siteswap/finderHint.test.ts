// The finder's hint for an empty result (src/siteswap/finderHint.ts): it names the single filters
// that, relaxed alone, would find patterns, and says so when none would.
import { describe, expect, it } from 'vitest';
import type { FinderQuery } from '../../src/siteswap/finder';
import { findPatterns } from '../../src/siteswap/finder';
import { emptyFinderSentence, finderRelaxations } from '../../src/siteswap/finderHint';

const base: FinderQuery = {
  mode: 'async',
  balls: 3,
  maxThrow: 5,
  period: 3,
  filter: 'all',
  primeOnly: false,
  include: [],
  exclude: [],
};

describe('finderRelaxations', () => {
  it('3 balls, period 3, must contain 55: more balls, another period, or no “Must contain”', () => {
    const q = { ...base, include: ['55'] };
    expect(findPatterns(q, () => {}).count).toBe(0);
    const r = finderRelaxations(q);
    expect(r.map((x) => x.words)).toEqual(['Balls 4', 'Period 4', 'empty “Must contain” (55)']);
    expect(emptyFinderSentence(r)).toBe(
      'No pattern matches these filters. Any one of these would find some: Balls 4; Period 4; empty “Must contain” (55).',
    );
    // Each one named does find a pattern.
    expect(findPatterns({ ...q, balls: 4 }, () => {}).count).toBeGreaterThan(0);
    expect(findPatterns({ ...q, period: 4 }, () => {}).count).toBeGreaterThan(0);
  });

  it('3 balls of period 1, excited only: a longer period, or every state', () => {
    const q: FinderQuery = { ...base, period: 1, filter: 'excited' };
    expect(findPatterns(q, () => {}).count).toBe(0);
    expect(finderRelaxations(q).map((x) => x.words)).toEqual(['Period 2', 'States: all']);
  });

  it('says so when no single change helps', () => {
    expect(emptyFinderSentence([])).toBe(
      'No pattern matches these filters, and changing any one of them alone finds none either: relax two or more.',
    );
  });
});
