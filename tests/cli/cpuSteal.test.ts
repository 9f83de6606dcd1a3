// The benchmark's steal figure: percent of all CPU time between two /proc/stat readings.
import { describe, expect, it } from 'vitest';
import { readCpuTimes, stealPercent } from '../../src/cli/cpuSteal';

describe('stealPercent', () => {
  it('is the steal share of the CPU time between the readings', () => {
    expect(stealPercent({ steal: 10, total: 1000 }, { steal: 30, total: 1400 })).toBeCloseTo(5, 12);
  });
  it('is null when a reading is missing or no time passed', () => {
    expect(stealPercent(null, { steal: 1, total: 2 })).toBeNull();
    expect(stealPercent({ steal: 1, total: 2 }, { steal: 1, total: 2 })).toBeNull();
  });
  it('reads counters that only grow, where /proc/stat exists', () => {
    const a = readCpuTimes();
    if (a === null) return; // not Linux: nothing to read
    const b = readCpuTimes()!;
    expect(b.total).toBeGreaterThanOrEqual(a.total);
    expect(b.steal).toBeGreaterThanOrEqual(a.steal);
    expect(a.steal).toBeLessThanOrEqual(a.total);
  });
});
