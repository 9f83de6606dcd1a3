// Every library entry checked against the notation library and the director's verdict: valid,
// named with its true ball count, in the right category, marked when the app cannot juggle it,
// reachable by its link and by search; and the data file's reader, which refuses a malformed row.
import { describe, expect, it } from 'vitest';
import { unsupportedReason } from '../../src/control/verdict';
import { parseSiteswap, throwCharValue } from '../../src/siteswap';
import type { Pattern } from '../../src/siteswap/types';
import {
  LIBRARY_CATEGORIES,
  libraryLimitation,
  libraryLink,
  PATTERN_LIBRARY,
  readLibraryRows,
  searchLibrary,
  type LibraryPattern,
} from '../../src/ui/library/patternLibrary';
import rows from '../../src/ui/library/patterns.json';
import { parseSettings } from '../../src/ui/runtime/urlState';

/**
 * Two-juggler passing in Juggling Lab's form (`<3p|3p><3|3>`, one throw per juggler per beat, `p`
 * passes to the partner), which the notation library does not read. Valid when every
 * (juggler, beat) slot receives exactly one object; returns the object count, or a reason.
 */
function checkPassing(text: string): { objects: number } | { problem: string } {
  const groups = text.match(/<[^<>]*>/g);
  if (!groups || groups.join('') !== text) return { problem: 'not a sequence of <...|...> beats' };
  const period = groups.length;
  const landings = new Map<string, number>();
  let sum = 0;
  for (const [beat, group] of groups.entries()) {
    const sides = group.slice(1, -1).split('|');
    if (sides.length !== 2) return { problem: `beat ${beat} is not for two jugglers` };
    for (const [juggler, side] of sides.entries()) {
      const m = /^([0-9a-z])(p?)$/.exec(side);
      if (!m || throwCharValue(m[1]) < 0) return { problem: `"${side}" is not one throw` };
      const value = throwCharValue(m[1]);
      sum += value;
      const to = `${m[2] ? 1 - juggler : juggler}@${(beat + value) % period}`;
      landings.set(to, (landings.get(to) ?? 0) + 1);
    }
  }
  for (const [slot, n] of landings) if (n !== 1) return { problem: `${n} objects land at ${slot}` };
  if (landings.size !== 2 * period || sum % period !== 0) return { problem: 'a slot is empty' };
  return { objects: sum / period };
}

/** The count a name states ("3-ball ...", "6-club ...", "2 balls ..."), or null. */
function statedCount(name: string): number | null {
  const m = /^(\d+)[- ](ball|club|object)s?\b/.exec(name);
  return m ? Number(m[1]) : null;
}

function parsed(entry: LibraryPattern): Pattern {
  const r = parseSiteswap(entry.pattern);
  if (!r.ok) throw new Error(`${entry.pattern}: ${r.issues.map((i) => i.message).join('; ')}`);
  return r.value;
}

const notPassing = PATTERN_LIBRARY.filter((e) => e.category !== 'passing');
const passing = PATTERN_LIBRARY.filter((e) => e.category === 'passing');

describe('pattern library', () => {
  it('has at least 200 entries, every category well stocked, listed in category order', () => {
    expect(PATTERN_LIBRARY.length).toBeGreaterThanOrEqual(200);
    const order = LIBRARY_CATEGORIES.map((c) => c.id);
    expect(order).toEqual([
      'basics',
      'showers',
      'tricks',
      'excited',
      'sync',
      'multiplex',
      'passing',
    ]);
    for (const id of order)
      expect(PATTERN_LIBRARY.filter((e) => e.category === id).length).toBeGreaterThanOrEqual(15);
    const ranks = PATTERN_LIBRARY.map((e) => order.indexOf(e.category));
    expect(ranks).toEqual([...ranks].sort((a, b) => a - b));
  });

  it('has unique patterns, names and descriptions, each description a sentence', () => {
    for (const key of ['pattern', 'name', 'description'] as const) {
      const values = PATTERN_LIBRARY.map((e) => e[key]);
      const repeated = values.filter((v, i) => values.indexOf(v) !== i);
      expect(repeated, key).toEqual([]);
    }
    for (const e of PATTERN_LIBRARY) expect(e.description, e.name).toMatch(/^[A-Z].{15,}\.$/);
  });

  it.each(notPassing.map((e) => [e.pattern, e] as const))(
    '%s is valid notation, named with its ball count and filed by its kind',
    (_text, entry) => {
      const p = parsed(entry);
      const stated = statedCount(entry.name);
      if (stated !== null) expect(p.balls).toBe(stated);
      if (entry.category === 'multiplex') expect(['multiplex', 'sync-multiplex']).toContain(p.kind);
      else if (entry.category === 'sync') expect(p.kind).toBe('sync');
      else if (entry.category === 'basics' || entry.category === 'tricks')
        expect(p.kind).toBe('async');
      expect(['async', 'sync', 'multiplex', 'sync-multiplex']).toContain(p.kind);
    },
  );

  it('says which entries the app cannot juggle, as the verdict does', () => {
    for (const e of notPassing) {
      const reason = unsupportedReason(parsed(e));
      if (e.category === 'multiplex') {
        expect(reason, e.pattern).not.toBeNull();
        expect(libraryLimitation(e)).toMatch(/^multiplex: /);
      } else {
        expect(reason, e.pattern).toBeNull();
        expect(libraryLimitation(e)).toBeNull();
      }
    }
  });

  it.each(passing.map((e) => [e.pattern, e] as const))(
    '%s is valid two-juggler passing, refused by the parser with its own code',
    (_text, entry) => {
      const check = checkPassing(entry.pattern);
      expect(check).not.toHaveProperty('problem');
      if ('objects' in check) expect(check.objects).toBe(statedCount(entry.name));
      const r = parseSiteswap(entry.pattern);
      expect(r.ok).toBe(false);
      if (!r.ok)
        expect(new Set(r.issues.map((i) => i.code))).toEqual(new Set(['unsupported-passing']));
      expect(libraryLimitation(entry)).toMatch(/^passing: /);
    },
  );

  it('the passing check itself refuses a collision and a wrong form', () => {
    expect(checkPassing('<3p|3><3|3p>')).toEqual({ problem: '2 objects land at 1@1' });
    expect(checkPassing('<3p|3p|3p>')).toEqual({ problem: 'beat 0 is not for two jugglers' });
    expect(checkPassing('3p|3p')).toEqual({ problem: 'not a sequence of <...|...> beats' });
    expect(checkPassing('<3p|3p><3|3>')).toEqual({ objects: 6 });
  });

  it('excited entries start from an excited state in every rotation', () => {
    for (const e of PATTERN_LIBRARY.filter((x) => x.category === 'excited')) {
      const p = parsed(e);
      expect(p.ground, e.pattern).toBe(false);
      if (p.kind !== 'async') continue;
      for (let i = 1; i < e.pattern.length; i++) {
        const rotated = e.pattern.slice(i) + e.pattern.slice(0, i);
        const r = parseSiteswap(rotated);
        expect(r.ok && r.value.ground, rotated).toBe(false);
      }
    }
  });

  it('links to each entry in the app URL format, read back without a notice', () => {
    for (const e of PATTERN_LIBRARY) {
      const link = libraryLink(e);
      expect(link.startsWith('?pattern=')).toBe(true);
      expect(parseSettings(link)).toMatchObject({ settings: { pattern: e.pattern }, notices: [] });
    }
    const box = PATTERN_LIBRARY.find((e) => e.pattern === '(4,2x)*');
    expect(box && libraryLink(box)).toBe('?pattern=(4,2x)*');
    const ultimates = PATTERN_LIBRARY.find((e) => e.pattern === '<3p|3p>');
    expect(ultimates && libraryLink(ultimates)).toBe('?pattern=%3C3p%7C3p%3E');
  });
});

describe('searchLibrary', () => {
  const found = (q: string) => searchLibrary(q).map((e) => e.pattern);

  it('matches names, categories and notation, every word, without case', () => {
    expect(found('')).toHaveLength(PATTERN_LIBRARY.length);
    expect(found('SHOWER')).toEqual(expect.arrayContaining(['51', '71', '(4x,2x)']));
    expect(found('shower')).not.toContain('3');
    expect(found('box')).toEqual(['(4,2x)*', '(4,2x)(2x,4)']);
    expect(found('5-ball multiplex')).toEqual(
      PATTERN_LIBRARY.filter((e) => e.category === 'multiplex' && e.name.startsWith('5-ball')).map(
        (e) => e.pattern,
      ),
    );
    expect(found('passing')).toHaveLength(passing.length);
    expect(found('no such pattern anywhere')).toEqual([]);
  });

  it('finds notation with or without spaces, also inside longer patterns', () => {
    expect(found('(4, 2x)')).toEqual(['(4,2x)*', '(4,2x)(2x,4)']);
    expect(found('7531')).toEqual(['7531', '97531', 'b97531', 'db97531']);
    expect(found('[54]')).toEqual(['24[54]', '[54]24', '[54][22]2', '[54]5']);
  });
});

describe('readLibraryRows (patterns.json)', () => {
  const row = { pattern: '3', name: '3-ball cascade', description: 'The first pattern.' };
  const withBasics = (basics: unknown): Record<string, unknown> => ({
    ...Object.fromEntries(LIBRARY_CATEGORIES.map((c) => [c.id, []])),
    basics,
  });

  it('reads the data file into the library, each row with its category, in category order', () => {
    expect(readLibraryRows(rows)).toEqual(PATTERN_LIBRARY);
    expect(PATTERN_LIBRARY.length).toBe(Object.values(rows).flat().length);
    expect(readLibraryRows(withBasics([row]))).toEqual([{ ...row, category: 'basics' }]);
  });

  it('refuses a missing or unknown category, and data that is not an object', () => {
    const { sync: _sync, ...noSync } = withBasics([row]);
    expect(() => readLibraryRows(noSync)).toThrow('library category sync is not a list of rows');
    expect(() => readLibraryRows({ ...withBasics([]), juggling: [] })).toThrow(
      'unknown library categories: juggling',
    );
    expect(() => readLibraryRows([row])).toThrow('not an object of categories');
    expect(() => readLibraryRows(null)).toThrow('not an object of categories');
  });

  it('refuses a row with a missing, empty, non-string or unknown field, naming the row', () => {
    expect(() => readLibraryRows(withBasics([row, { ...row, name: '' }]))).toThrow(
      'library row basics[1] needs a non-empty string name',
    );
    expect(() => readLibraryRows(withBasics([{ pattern: '3', name: 'x' }]))).toThrow(
      'library row basics[0] needs a non-empty string description',
    );
    expect(() => readLibraryRows(withBasics([{ ...row, pattern: 3 }]))).toThrow(
      'library row basics[0] needs a non-empty string pattern',
    );
    expect(() => readLibraryRows(withBasics([{ ...row, balls: 3 }]))).toThrow(
      'library row basics[0] has unknown fields: balls',
    );
    expect(() => readLibraryRows(withBasics(['3']))).toThrow(
      'library row basics[0] is not an object',
    );
  });
});
