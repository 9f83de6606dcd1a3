// Unit tests for the fixed-step accumulator: steps track simulated time, independent of frame rate.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { MAX_STEPS_PER_FRAME, SIM_STEP_S, StepClock } from '../../src/ui/runtime/stepClock';

describe('StepClock', () => {
  it('runs 100 steps per simulated second at any frame rate', () => {
    for (const fps of [30, 59.94, 60, 144, 240]) {
      const clock = new StepClock();
      let steps = 0;
      for (let i = 0; i < Math.round(fps * 10); i++) steps += clock.advance(1 / fps, 1);
      expect(Math.abs(steps - 1000)).toBeLessThanOrEqual(1);
    }
  });

  it('scales with speed', () => {
    const clock = new StepClock();
    let steps = 0;
    for (let i = 0; i < 600; i++) steps += clock.advance(1 / 60, 0.1);
    expect(Math.abs(steps - 100)).toBeLessThanOrEqual(1);
  });

  it('caps long frames and never goes negative', () => {
    const clock = new StepClock();
    expect(clock.advance(5, 2)).toBe(MAX_STEPS_PER_FRAME);
    expect(clock.advance(-1, 1)).toBe(0);
    expect(clock.advance(Number.NaN, 1)).toBe(0);
    expect(clock.advance(0.016, 0)).toBe(0);
  });

  it('never owes more than one step between frames', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: 0.001, max: 0.05, noNaN: true }), {
          minLength: 1,
          maxLength: 200,
        }),
        fc.double({ min: 0.1, max: 2, noNaN: true }),
        (frames, speed) => {
          const clock = new StepClock();
          let steps = 0;
          let wanted = 0;
          for (const f of frames) {
            steps += clock.advance(f, speed);
            wanted += f * speed;
            expect(wanted - steps * SIM_STEP_S).toBeGreaterThan(-1e-6);
            expect(wanted - steps * SIM_STEP_S).toBeLessThan(SIM_STEP_S + 1e-6);
          }
        },
      ),
    );
  });
});
