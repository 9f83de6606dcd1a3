// Unit tests of the director's pure parts: beat clock, throw plan, start-up, throw targets.
import { describe, expect, it } from 'vitest';
import { createBeatClock, stepsUntil } from '../../src/control/director/clock';
import {
  asyncValuesSegment,
  patternSegment,
  runPlan,
  slotsToState,
  ThrowPlan,
  type BallSlot,
} from '../../src/control/director/plan';
import { startupPlan } from '../../src/control/director/startup';
import {
  ballisticPositionM,
  descendingCrossingTimeS,
  throwVelocityMps,
} from '../../src/control/director/targets';
import type { Hand, Pattern } from '../../src/siteswap/types';

/** A hand-written async vanilla Pattern (the tests must not depend on the parser's details). */
function asyncPattern(values: number[]): Pattern {
  const period = values.length;
  const balls = values.reduce((a, b) => a + b, 0) / period;
  return {
    input: values.join(''),
    normalized: values.join(''),
    kind: 'async',
    balls,
    period,
    maxThrow: Math.max(...values),
    ground: true,
    state: '',
    schedule: {
      period,
      sync: false,
      throws: values
        .map((value, beat) => ({
          beat,
          hand: (beat & 1) as Hand,
          value,
          dest: ((beat + value) & 1) as Hand,
          landBeat: beat + value,
          multiplexIndex: 0,
          start: beat,
          end: beat + 1,
        }))
        .filter((t) => t.value > 0),
    },
  };
}

/** (4,4): both hands throw a 4 to themselves on even beats. */
function sync44(): Pattern {
  const throws = [0, 1].map((hand) => ({
    beat: 0,
    hand: hand as Hand,
    value: 4,
    dest: hand as Hand,
    landBeat: 4,
    multiplexIndex: 0,
    start: 0,
    end: 5,
  }));
  return {
    input: '(4,4)',
    normalized: '(4,4)',
    kind: 'sync',
    balls: 4,
    period: 2,
    maxThrow: 4,
    ground: true,
    state: '',
    schedule: { period: 2, sync: true, throws },
  };
}

/** Slots of a pattern at beat 0 from its start-up plan. */
function startSlots(plan: ThrowPlan, lookback: number): BallSlot[] {
  const s = startupPlan(plan, lookback);
  return [
    ...s.held.map((h) => ({ hand: h.hand, beat: h.beat })),
    ...s.fed.map((f) => ({ hand: f.dest, beat: f.landBeat })),
  ];
}

describe('beat clock', () => {
  it('puts beats half a hand period apart from beat 0', () => {
    const c = createBeatClock(0.5, 0.35);
    expect(c.beatS).toBe(0.25);
    expect(c.timeOfBeat(0)).toBeCloseTo(0.35, 12);
    expect(c.timeOfBeat(4)).toBeCloseTo(1.35, 12);
    expect(c.beatAtOrBefore(0.35)).toBe(0);
    expect(c.beatAtOrBefore(0.34)).toBe(-1);
    expect(c.beatAtOrBefore(c.timeOfBeat(7))).toBe(7);
    expect(c.beatAtOrBefore(0)).toBe(-2);
  });
  it('counts the control steps to a beat: the nearest step, the earlier one on a tie', () => {
    const dt = 0.01;
    // Beat 0 of a 0.55 s hand period with dwell 0.7 is at 0.385 s, half-way between two steps.
    const c = createBeatClock(0.55, 0.385);
    const counts = [0.36, 0.37, 0.38, 0.39].map((now) => stepsUntil(c.timeOfBeat(0), now, dt));
    expect(counts).toEqual([2, 1, 0, 0]);
    // On the step grid it is exact, and a count never goes up as time advances.
    expect(stepsUntil(0.35, 0.3, dt)).toBe(5);
    expect(stepsUntil(0.35, 0.35, dt)).toBe(0);
    let last = Infinity;
    for (let k = 0; k <= 60; k++) {
      const n = stepsUntil(c.timeOfBeat(3), k * dt, dt);
      expect(n).toBeLessThanOrEqual(last);
      if (last !== Infinity && last > 0) expect(n).toBe(last - 1);
      last = n;
    }
  });

  it('refuses a non-positive hand period', () => {
    expect(() => createBeatClock(0, 0)).toThrow(/positive/);
  });
});

describe('throw plan', () => {
  it('alternates hands on async beats, right on even, also for odd periods', () => {
    const plan = new ThrowPlan(patternSegment(asyncPattern([3]), 0));
    for (let b = -3; b < 6; b++) {
      const [t] = plan.throwsAt(b);
      expect(t.hand).toBe(b & 1);
      expect(t.dest).toBe((b + 1) & 1);
      expect(t.landBeat).toBe(b + 3);
      expect(t.kind).toBe('throw');
    }
  });
  it('reads 531 by phase and marks a 2 as a hold', () => {
    const plan = new ThrowPlan(patternSegment(asyncPattern([5, 3, 1]), 0));
    expect([0, 1, 2, 3, 4, 5].map((b) => plan.throwsAt(b)[0].value)).toEqual([5, 3, 1, 5, 3, 1]);
    const hold = new ThrowPlan(patternSegment(asyncPattern([4, 2, 3]), 0));
    expect(hold.throwsAt(1)[0].kind).toBe('hold');
    expect(hold.throwsAt(1)[0].dest).toBe(1);
  });
  it('keeps sync hands as written on even beats, nothing on odd beats', () => {
    const plan = new ThrowPlan(patternSegment(sync44(), 0));
    expect(plan.throwsAt(2).map((t) => [t.hand, t.dest, t.landBeat])).toEqual([
      [0, 0, 6],
      [1, 1, 6],
    ]);
    expect(plan.throwsAt(3)).toEqual([]);
    expect(() => patternSegment(sync44(), 1)).toThrow(/even beat/);
  });
  it('finds the next period boundary and switches there through a transition', () => {
    const plan = new ThrowPlan(patternSegment(asyncPattern([5, 3, 1]), 0));
    expect(plan.nextPhaseZeroBeat(4)).toBe(6);
    expect(plan.nextPhaseZeroBeat(6)).toBe(6);
    expect(plan.nextPhaseZeroBeat(4, true)).toBe(6);
    expect(plan.nextPhaseZeroBeat(7, true)).toBe(12);
    expect(() => plan.switchAt(4, [patternSegment(asyncPattern([3]), 4)])).toThrow(/boundary/);
    // 531 -> 3 needs no transition throws (both have state 111).
    plan.switchAt(6, [patternSegment(asyncPattern([3]), 6)]);
    expect(plan.throwsAt(5)[0].value).toBe(1);
    expect(plan.throwsAt(6)[0].value).toBe(3);
    expect(plan.throwsAt(100)[0].value).toBe(3);
  });
});

describe('running the plan (ball bookkeeping)', () => {
  it('keeps the cascade and 531 free of collisions for many periods from the start-up', () => {
    for (const values of [
      [3],
      [5],
      [5, 3, 1],
      [4, 4, 1],
      [7],
      [9, 7, 5, 3, 1],
      [5, 5, 5, 1],
      [8, 0, 1],
    ]) {
      const plan = new ThrowPlan(patternSegment(asyncPattern(values), 0));
      const slots = startSlots(plan, Math.max(...values));
      const balls = values.reduce((a, b) => a + b, 0) / values.length;
      expect(slots).toHaveLength(balls);
      const run = runPlan(plan, slots, 0, 60);
      expect(run.problems).toEqual([]);
      expect(run.slots).toHaveLength(balls);
    }
  });
  it('reports a throw with no ball and a collision', () => {
    const plan = new ThrowPlan(patternSegment(asyncPattern([3]), 0));
    const run = runPlan(plan, [{ hand: 0, beat: 0 }], 0, 3);
    expect(run.problems.map((p) => [p.beat, p.message])).toEqual([
      [1, 'a 3 is planned but no ball is there'],
      [2, 'a 3 is planned but no ball is there'],
    ]);
    const two = runPlan(
      plan,
      [
        { hand: 0, beat: 0 },
        { hand: 0, beat: 0 },
      ],
      0,
      1,
    );
    expect(two.problems[0].message).toMatch(/2 balls due/);
  });
  it('adds a ball as in the thesis Fig. 11: 2 -> 3 by throwing 3s on beats 4 and 5', () => {
    const plan = new ThrowPlan(patternSegment(asyncPattern([2]), 0));
    let slots = startSlots(plan, 2);
    slots = runPlan(plan, slots, 0, 4).slots;
    plan.switchAt(4, [
      asyncValuesSegment('2 -> 3', 4, [3, 3]),
      patternSegment(asyncPattern([3]), 6),
    ]);
    const after = runPlan(plan, slots, 4, 6);
    expect(after.problems).toEqual([]);
    // Beat 6 is the free slot for the new ball: state from beat 6 is 0 1 1.
    expect(slotsToState(after.slots, 6)).toEqual([0, 1, 1]);
    const withNew = [...after.slots, { hand: 0 as Hand, beat: 6 }];
    expect(runPlan(plan, withNew, 6, 40).problems).toEqual([]);
  });
  it('removes a ball by storing it: 3 -> 2', () => {
    const plan = new ThrowPlan(patternSegment(asyncPattern([3]), 0));
    let slots = startSlots(plan, 3);
    slots = runPlan(plan, slots, 0, 6).slots;
    // Store the ball due at beat 6, then 2s: the two left are due on 7 and 8 and stay in hand.
    plan.switchAt(6, [
      asyncValuesSegment('3 -> 2', 6, [0], new Set([0])),
      patternSegment(asyncPattern([2]), 7),
    ]);
    const run = runPlan(plan, slots, 6, 30);
    expect(run.problems).toEqual([]);
    expect(run.slots).toHaveLength(2);
  });
});

describe('start-up', () => {
  it('holds the first ball of each hand and feeds the others along the pattern', () => {
    const plan = new ThrowPlan(patternSegment(asyncPattern([5]), 0));
    const s = startupPlan(plan, 5);
    expect(s.held).toEqual([
      { hand: 0, beat: 0 },
      { hand: 1, beat: 1 },
    ]);
    // Balls due on beats 2, 3, 4 were thrown as 5s on beats -3, -2, -1.
    expect(s.fed.map((f) => [f.beat, f.hand, f.value, f.dest, f.landBeat])).toEqual([
      [-3, 1, 5, 0, 2],
      [-2, 0, 5, 1, 3],
      [-1, 1, 5, 0, 4],
    ]);
  });
  it('feeds a hand its own ball when a thrown ball reaches it first (801)', () => {
    const s = startupPlan(new ThrowPlan(patternSegment(asyncPattern([8, 0, 1]), 0)), 8);
    // Due: beat 0 (right), beat 2 (right), beat 5 (left). The left hand first throws on beat 3
    // (the 1 from beat 2), so its ball for beat 5 is fed in, not held from the start.
    expect(s.held).toEqual([{ hand: 0, beat: 0 }]);
    expect(s.fed.map((f) => [f.dest, f.landBeat])).toEqual([
      [0, 2],
      [1, 5],
    ]);
  });
  it('starts 531 with a ball in each hand and one fed in', () => {
    const s = startupPlan(new ThrowPlan(patternSegment(asyncPattern([5, 3, 1]), 0)), 5);
    expect(s.held).toHaveLength(2);
    expect(s.fed).toHaveLength(1);
  });
});

describe('throw targets', () => {
  it('is the thesis eq. 2.2-2.3 for release and catch at one height', () => {
    // A 3 at 0.5 s hand period, dwell 0.7: T = 0.5 (1.5 - 0.7) = 0.4 s.
    const [vx, vy] = throwVelocityMps([-0.25, 1.0], [0.3, 1.0], 0.4);
    expect(vx).toBeCloseTo(0.55 / 0.4, 12);
    expect(vy).toBeCloseTo((9.81 * 0.4) / 2, 12);
  });
  it('lands a ball where and when it was aimed, also between heights', () => {
    const from: [number, number] = [-0.2, 1.1];
    const to: [number, number] = [0.35, 0.95];
    const v = throwVelocityMps(from, to, 0.9);
    const [x, y] = ballisticPositionM(from, v, 0.9);
    expect(x).toBeCloseTo(to[0], 10);
    expect(y).toBeCloseTo(to[1], 10);
    expect(descendingCrossingTimeS(from[1], v[1], to[1])).toBeCloseTo(0.9, 10);
    expect(descendingCrossingTimeS(1, 1, 3)).toBeNull();
  });
});
