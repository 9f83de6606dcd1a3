// The generator: counts against (b+1)^p - b^p with rotations distinct, de-duplicated classes,
// ground/excited filters, and known lists.
import { describe, expect, it } from 'vitest';
import {
  countPatterns,
  generatePatterns,
  parseSiteswap,
  searchPatterns,
} from '../../src/siteswap/index';

const texts = (o: Parameters<typeof generatePatterns>[0]) => generatePatterns(o).map((p) => p.text);

describe('counts with rotations distinct match (b+1)^p - b^p', () => {
  // All sequences of length p with exactly b balls; no throw can exceed b p.
  const cases: [number, number][] = [];
  for (let b = 0; b <= 4; b++) for (let p = 1; p <= 4; p++) if (b * p <= 32) cases.push([b, p]);
  cases.push([2, 5], [3, 5], [1, 7]);
  it.each(cases)('b=%i p=%i', (b, p) => {
    const n = countPatterns({ balls: b, maxThrow: b * p, period: p, distinctRotations: true });
    expect(n).toBe((b + 1) ** p - b ** p);
  });
});

/** Rotation class key: the greatest rotation. */
function classKey(s: string): string {
  let best = s;
  for (let r = 1; r < s.length; r++) {
    const t = s.slice(r) + s.slice(0, r);
    if (t > best) best = t;
  }
  return best;
}

describe('rotations de-duplicated', () => {
  it('one pattern per rotation class, the same classes as the distinct listing', () => {
    for (const [b, h, p] of [
      [3, 5, 3],
      [3, 7, 4],
      [4, 7, 3],
      [2, 6, 5],
    ]) {
      const distinct = texts({
        balls: b,
        maxThrow: h,
        period: p,
        distinctRotations: true,
        includeRepeats: false,
      });
      const dedup = texts({ balls: b, maxThrow: h, period: p });
      expect(new Set(dedup.map(classKey)).size).toBe(dedup.length);
      expect(new Set(dedup.map(classKey))).toEqual(new Set(distinct.map(classKey)));
    }
  });
  it('3 balls, max 5, period 3: 423 441 504 522 531 (504 is excited)', () => {
    const all = generatePatterns({ balls: 3, maxThrow: 5, period: 3 });
    expect(all.map((p) => p.text)).toEqual(['423', '441', '504', '522', '531']);
    expect(all.filter((p) => !p.ground).map((p) => p.text)).toEqual(['504']);
  });
  it('ground and excited split the full list', () => {
    const o = { balls: 4, maxThrow: 8, period: 4 };
    const all = texts(o);
    const ground = texts({ ...o, filter: 'ground' });
    const excited = texts({ ...o, filter: 'excited' });
    expect([...ground, ...excited].sort()).toEqual([...all].sort());
    for (const g of ground) {
      const r = parseSiteswap(g);
      expect(r.ok && r.value.ground).toBe(true);
    }
    for (const e of excited) {
      // No rotation of an excited pattern is ground.
      for (let k = 0; k < e.length; k++) {
        const r = parseSiteswap(e.slice(k) + e.slice(0, k));
        expect(r.ok && r.value.ground).toBe(false);
      }
    }
  });
  it('3 balls period 2: 42 is the only ground pattern, 51 and 60 are excited', () => {
    expect(texts({ balls: 3, maxThrow: 6, period: 2, filter: 'ground' })).toEqual(['42']);
    expect(texts({ balls: 3, maxThrow: 6, period: 2, filter: 'excited' })).toEqual(['51', '60']);
  });
  it('repeats are left out unless asked for', () => {
    expect(texts({ balls: 3, maxThrow: 3, period: 2 })).toEqual([]);
    expect(texts({ balls: 3, maxThrow: 3, period: 2, includeRepeats: true })).toEqual(['33']);
  });
  it('limit stops early', () => {
    expect(generatePatterns({ balls: 5, maxThrow: 9, period: 5, limit: 7 })).toHaveLength(7);
  });
  it('rejects out-of-range options with a RangeError', () => {
    expect(() => generatePatterns({ balls: -1, maxThrow: 5, period: 3 })).toThrow(/balls/);
    expect(() => generatePatterns({ balls: 3, maxThrow: 5, period: 0 })).toThrow(/period/);
  });
});

describe('limits that limit (issue 15)', () => {
  const options = { balls: 5, maxThrow: 9, period: 5 };

  it('limit 0 gives no pattern', () => {
    expect(generatePatterns({ ...options, limit: 0 })).toEqual([]);
    expect(searchPatterns({ ...options, limit: 0 }, () => true)).toEqual({
      count: 0,
      nodes: 0,
      stopped: 'limit',
    });
  });

  it('a node budget returns the first patterns of the listing and says it stopped', () => {
    const all = generatePatterns(options).map((p) => p.text);
    const found: string[] = [];
    const r = searchPatterns({ ...options, maxNodes: 600 }, (p) => {
      found.push(p.text);
    });
    expect(r.stopped).toBe('nodes');
    expect(r.nodes).toBe(600);
    expect(found.length).toBeGreaterThan(0);
    expect(found.length).toBeLessThan(all.length);
    expect(found).toEqual(all.slice(0, found.length));
    expect(searchPatterns(options, () => true)).toMatchObject({ count: all.length, stopped: null });
  });

  it('finds the first patterns of a long period at once (only greatest rotations are walked)', () => {
    // Before, the de-duplicated search walked every sequence in lexicographic order and kept only
    // greatest rotations, which start with their largest throw and so come late: 0 of 2 patterns
    // of period 16 in 200 million nodes.
    const r = searchPatterns({ balls: 3, maxThrow: 35, period: 16, limit: 2 }, () => true);
    expect(r).toMatchObject({ count: 2, stopped: 'limit' });
    expect(r.nodes).toBeLessThan(5_000_000);
  });

  it('a deadline stops a search that would run for minutes', () => {
    let clock = 0;
    const r = searchPatterns(
      { balls: 3, maxThrow: 35, period: 30, deadline: { nowMs: () => clock++, atMs: 10 } },
      () => true,
    );
    expect(r.stopped).toBe('time');
    // The clock is read every 4096 nodes; the eleventh read (10 ms) stops it.
    expect(r.nodes).toBe(11 * 4096);
  });
});
