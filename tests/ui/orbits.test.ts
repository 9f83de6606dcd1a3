// Unit tests for orbit finding on hand-written schedules (independent of the parser).
import { describe, expect, it } from 'vitest';
import type { Hand, Schedule, ScheduledThrow } from '../../src/siteswap/types';
import { orbitOfThrow, throwOrbits } from '../../src/ui/runtime/orbits';

/** Async vanilla schedule of `values` (right hand on even beats), built by hand for the test. */
function asyncSchedule(values: number[]): Schedule {
  const period = values.length;
  const throws: ScheduledThrow[] = values.flatMap((value, beat) => {
    if (value === 0) return [];
    const hand = (beat % 2) as Hand;
    const dest = ((beat + value) % 2) as Hand;
    return [
      {
        beat,
        hand,
        value,
        dest,
        landBeat: beat + value,
        multiplexIndex: 0,
        start: beat,
        end: beat + 1,
      },
    ];
  });
  return { period, sync: false, throws };
}

describe('throwOrbits', () => {
  it('531 has two orbits: 5-1 and 3', () => {
    const s = asyncSchedule([5, 3, 1]);
    const orbits = throwOrbits(s);
    const byValue = new Map<number, Set<number>>();
    s.throws.forEach((t, i) =>
      byValue.set(t.value, (byValue.get(t.value) ?? new Set()).add(orbits[i])),
    );
    expect(new Set(orbits).size).toBe(2);
    expect([...byValue.get(5)!]).toEqual([...byValue.get(1)!]);
    expect(byValue.get(3)!.has([...byValue.get(5)!][0])).toBe(false);
  });

  it('a 3-ball cascade is one orbit; 441 is one orbit; 4 has two (one per hand)', () => {
    expect(new Set(throwOrbits(asyncSchedule([3]))).size).toBe(1);
    expect(new Set(throwOrbits(asyncSchedule([4, 4, 1]))).size).toBe(1);
    expect(new Set(throwOrbits(asyncSchedule([4, 4]))).size).toBe(2);
  });

  it('maps a reported throw back to its orbit by hand and value', () => {
    const s = asyncSchedule([5, 3, 1]);
    const orbits = throwOrbits(s);
    expect(orbitOfThrow(s, orbits, 0, 5)).toBe(orbitOfThrow(s, orbits, 1, 1));
    expect(orbitOfThrow(s, orbits, 0, 7)).toBe(-1);
  });
});
