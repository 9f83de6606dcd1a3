// The body's reach: the stored fastest stroke still releases at BODY_REACH_MPS (so the verdict's
// "beyond reach" stays a fact about this body), and the search finds fast strokes on its own.
import { describe, expect, it } from 'vitest';
import {
  MAX_RELEASE_OFFSET_M,
  MAX_SIDEWAYS,
  measurePrecision,
  measureReach,
  PRECISION_MAX_OFFSET_M,
  PRECISION_WITNESS,
  precisionOutcome,
  REACH_WITNESS,
  strokeOutcome,
} from '../../src/env/bodyReach';
import { BODY_REACH_MPS } from '../../src/control/director/targets';

describe('body reach', () => {
  it('the stored stroke releases at the reach the verdict uses, near the throw point', () => {
    const w = REACH_WITNESS;
    const r = strokeOutcome({ value: w.value, timeLeftS: w.timeLeftS }, w.stroke, w.segments);
    expect(r.speed).toBeGreaterThanOrEqual(BODY_REACH_MPS - 0.005);
    expect(r.sideways).toBeLessThan(MAX_SIDEWAYS);
    expect(r.offsetM).toBeLessThanOrEqual(MAX_RELEASE_OFFSET_M);
    // The scripted controller's 10.5 m/s was that controller's limit, not the body's.
    expect(BODY_REACH_MPS).toBeGreaterThan(10.5);
  });

  it('a small search beats the reference controller without any policy', () => {
    const r = measureReach(
      { value: 11, timeLeftS: 0.35 },
      { segments: 6, population: 64, elites: 8, iterations: 25, seed: 1 },
    );
    expect(r.reachMps).toBeGreaterThan(10.5);
    expect(r.sidewaysFraction).toBeLessThan(MAX_SIDEWAYS);
    const again = strokeOutcome({ value: 11, timeLeftS: 0.35 }, r.stroke, 6);
    expect(again.speed).toBeCloseTo(r.reachMps, 9);
  });

  it('the stored precise stroke lands a 12.9 m/s throw within millimetres: the body is that precise', () => {
    const w = PRECISION_WITNESS;
    const r = precisionOutcome(w.case, w.stroke, w.segments);
    expect(r.wantedMps).toBeGreaterThan(12.9);
    // The learned throws miss such throws by 1-1.5 % (0.2-0.3 m/s sideways): the policy's limit.
    expect(r.aimedError).toBeLessThan(0.001);
    expect(r.landingMissM).toBeLessThan(0.01);
    expect(r.offsetM).toBeLessThanOrEqual(PRECISION_MAX_OFFSET_M);
  });

  it('a small precision search finds a high throw more precise than the learned throw', () => {
    const c = { value: 11, handPeriodS: 0.55, dwellRatio: 0.7, timeLeftS: 0.3 };
    const r = measurePrecision(c, {
      segments: 6,
      population: 96,
      elites: 10,
      iterations: 40,
      seed: 3,
    });
    expect(r.offsetM).toBeLessThanOrEqual(PRECISION_MAX_OFFSET_M);
    expect(r.aimedError).toBeLessThan(0.01);
    expect(precisionOutcome(c, r.stroke, 6).aimedError).toBeCloseTo(r.aimedError, 12);
  });
});
