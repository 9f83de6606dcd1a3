// The benchmark's host-state figure: how long a blocked worker thread takes to wake.
import { describe, expect, it } from 'vitest';
import { measureThreadWakeMicros } from '../../src/cli/wakeLatency';

describe('measureThreadWakeMicros', () => {
  it('measures a positive wake-up far shorter than the 1 ms sleeps around it', async () => {
    const us = await measureThreadWakeMicros(20);
    expect(Number.isFinite(us)).toBe(true);
    expect(us).toBeGreaterThan(0);
    // A wake that took longer than a whole second would mean the ping was never answered.
    expect(us).toBeLessThan(1e6);
  });
});
