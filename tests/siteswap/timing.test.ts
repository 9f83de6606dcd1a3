// Thesis eq. 2.1-2.3: flight time, dwell, vertical and horizontal speed with units.
import { describe, expect, it } from 'vitest';
import {
  apexHeightM,
  beatSeconds,
  defaultTimingOptions,
  horizontalSpeedMps,
  throwTiming,
} from '../../src/siteswap/index';

const opts = { handPeriodS: 0.5, dwellRatio: 0.7 };

describe('throwTiming', () => {
  it('value 3 at a 0.5 s hand period: 0.4 s in the air, 1.962 m/s up', () => {
    const t = throwTiming(3, opts);
    expect(t.flightTimeS).toBeCloseTo(0.4, 12);
    expect(t.dwellS).toBeCloseTo(0.35, 12);
    expect(t.verticalSpeedMps).toBeCloseTo(1.962, 12);
  });
  it('value 9 needs about 9.3 m/s and value 11 about 11.8 m/s (thesis eq. 2.2)', () => {
    expect(throwTiming(9, opts).verticalSpeedMps).toBeCloseTo(9.3195, 4);
    expect(throwTiming(11, opts).verticalSpeedMps).toBeCloseTo(11.772, 3);
  });
  it('value 1 uses its own dwell ratio (0.2 by default)', () => {
    expect(throwTiming(1, opts).flightTimeS).toBeCloseTo(0.15, 12);
    expect(throwTiming(1, { ...opts, dwellRatioValue1: 0.1 }).flightTimeS).toBeCloseTo(0.2, 12);
  });
  it('value 0 is an empty hand', () => {
    expect(throwTiming(0, opts)).toEqual({ flightTimeS: 0, dwellS: 0, verticalSpeedMps: 0 });
  });
  it('defaults follow the thesis (0.5 s, 0.7, 0.2)', () => {
    expect(defaultTimingOptions()).toEqual({
      handPeriodS: 0.5,
      dwellRatio: 0.7,
      dwellRatioValue1: 0.2,
    });
    expect(beatSeconds(0.5)).toBe(0.25);
  });
  it('rejects options out of range', () => {
    expect(() => throwTiming(3, { handPeriodS: 0, dwellRatio: 0.7 })).toThrow(/handPeriodS/);
    expect(() => throwTiming(3, { handPeriodS: 0.5, dwellRatio: 1.2 })).toThrow(/dwellRatio/);
    expect(() => throwTiming(2.5, opts)).toThrow(/whole number/);
    expect(() => throwTiming(1, { ...opts, dwellRatioValue1: 0.6 })).toThrow(/no flight time/);
  });
});

describe('horizontal speed and apex', () => {
  it('eq. 2.3: distance over flight time', () => {
    expect(horizontalSpeedMps(0.6, 0.4)).toBeCloseTo(1.5, 12);
    expect(() => horizontalSpeedMps(0.6, 0)).toThrow(/flightTimeS/);
  });
  it('apex of a throw that lands at release height is g T^2 / 8', () => {
    const t = throwTiming(5, opts);
    expect(apexHeightM(t.verticalSpeedMps)).toBeCloseTo((9.81 * t.flightTimeS ** 2) / 8, 12);
  });
});
