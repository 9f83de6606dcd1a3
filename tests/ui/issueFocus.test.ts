// The page's pattern issues (src/ui/runtime/issueFocus.ts): `532` gets the one sentence that
// explains it, with the sums that would work, not three; other invalid patterns keep theirs.
import { describe, expect, it } from 'vitest';
import { parsePattern } from '../../src/ui/runtime/jugglerFactory';
import { explainingIssues } from '../../src/ui/runtime/issueFocus';

function issuesOf(text: string) {
  const r = parsePattern(text);
  if (r.ok) throw new Error(`${text} should be invalid`);
  return r.issues;
}

describe('explainingIssues', () => {
  it('532: one sentence, the average, with the nearest sums that make a pattern', () => {
    expect(issuesOf('532').length).toBeGreaterThan(1);
    const shown = explainingIssues(issuesOf('532'));
    expect(shown.map((i) => i.code)).toEqual(['average-not-integer']);
    expect(shown[0].message).toBe(
      'average 3.33 is not a whole number of balls (throws sum to 10 over 3 beats): lower it by 1 (to 9) or raise it by 2 (to 12), so every ball has a beat to land on',
    );
    expect([shown[0].start, shown[0].end]).toEqual([0, 3]);
  });

  it('a whole average keeps its landing issues (they are the explanation then)', () => {
    const issues = issuesOf('432');
    expect(issues.some((i) => i.code === 'average-not-integer')).toBe(false);
    expect(explainingIssues(issues)).toEqual(issues);
  });
});
