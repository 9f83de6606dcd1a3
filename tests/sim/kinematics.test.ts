// Arm kinematics and ballistics: IK round trips, the Jacobian against finite differences, the
// velocity pseudo-inverse, throw targets (thesis eq. 2.1-2.3) and the catching-line crossing.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  airTimeS,
  armLengths,
  ballisticVelocity,
  defaultJugglerDef,
  palmJacobian,
  palmPosition,
  solvePalmIk,
} from '../../src/sim';
import { jointSpeedsForPalmVelocity } from '../../src/sim/kinematics';
import { descendingCrossing } from '../../src/env';

const def = defaultJugglerDef();
const len = armLengths(def);
const angle = (lo: number, hi: number) => fc.double({ min: lo, max: hi, noNaN: true });

describe('arm kinematics', () => {
  it('IK reproduces the palm position and hand angle of any elbow-flexed pose', () => {
    fc.assert(
      fc.property(angle(-2.6, 0.9), angle(0.05, 2.6), angle(-1.2, 1.2), (q1, q2, q3) => {
        const p = new Float64Array(2);
        palmPosition(len, [q1, q2, q3], p);
        const q = new Float64Array(3);
        expect(solvePalmIk(len, p[0], p[1], q1 + q2 + q3, q)).toBe(true);
        const p2 = new Float64Array(2);
        palmPosition(len, q, p2);
        expect(Math.hypot(p2[0] - p[0], p2[1] - p[1])).toBeLessThan(1e-9);
        expect(q[0] + q[1] + q[2]).toBeCloseTo(q1 + q2 + q3, 9);
        expect(q[1]).toBeGreaterThanOrEqual(0);
      }),
      { numRuns: 200, seed: 3 },
    );
  });

  it('IK reports a point out of reach and points the arm at it', () => {
    const q = new Float64Array(3);
    expect(solvePalmIk(len, 0, -2, 0, q)).toBe(false);
    expect(Math.abs(q[1])).toBeLessThan(1e-2); // straight elbow
  });

  it('the Jacobian matches finite differences', () => {
    const q = [-0.7, 1.4, 0.3];
    const J = new Float64Array(6);
    palmJacobian(len, q, J);
    const h = 1e-6;
    for (let k = 0; k < 3; k++) {
      const a = new Float64Array(2);
      const b = new Float64Array(2);
      const qp = [...q];
      const qm = [...q];
      qp[k] += h;
      qm[k] -= h;
      palmPosition(len, qp, a);
      palmPosition(len, qm, b);
      expect(J[k]).toBeCloseTo((a[0] - b[0]) / (2 * h), 6);
      expect(J[3 + k]).toBeCloseTo((a[1] - b[1]) / (2 * h), 6);
    }
  });

  it('the damped pseudo-inverse gives the wanted palm velocity away from singularities', () => {
    const q = [-0.68, 1.76, 0.42];
    const qd = new Float64Array(3);
    jointSpeedsForPalmVelocity(len, q, 0.2, 9.3, [1, 1, 1], 0.001, qd);
    const J = new Float64Array(6);
    palmJacobian(len, q, J);
    expect(J[0] * qd[0] + J[1] * qd[1] + J[2] * qd[2]).toBeCloseTo(0.2, 3);
    expect(J[3] * qd[0] + J[4] * qd[1] + J[5] * qd[2]).toBeCloseTo(9.3, 3);
    // A costlier joint moves less.
    const qd2 = new Float64Array(3);
    jointSpeedsForPalmVelocity(len, q, 0.2, 9.3, [1, 4, 1], 0.001, qd2);
    expect(Math.abs(qd2[1])).toBeLessThan(Math.abs(qd[1]));
  });
});

describe('ballistics', () => {
  it('follows thesis eq. 2.1-2.3 at equal heights without wind', () => {
    expect(airTimeS(3, 0.5, 0.7)).toBeCloseTo(0.4, 12);
    expect(airTimeS(1, 0.5, 0.2)).toBeCloseTo(0.15, 12);
    const v = ballisticVelocity(-0.09, 1.05, 0.25, 1.05, 0.4, 9.81);
    expect(v.vy).toBeCloseTo((9.81 * 0.4) / 2, 12);
    expect(v.vx).toBeCloseTo(0.34 / 0.4, 12);
  });

  it('lands exactly on the target with a height difference and wind', () => {
    const [x0, y0, x1, y1, t, g, w] = [0.1, 1.0, -0.3, 1.2, 0.9, 9.81, 1.3];
    const v = ballisticVelocity(x0, y0, x1, y1, t, g, w);
    expect(x0 + v.vx * t + 0.5 * w * t * t).toBeCloseTo(x1, 12);
    expect(y0 + v.vy * t - 0.5 * g * t * t).toBeCloseTo(y1, 12);
  });

  it('finds the descending crossing of the catching line, or none', () => {
    const out = new Float64Array(4);
    // Thrown up at 4 m/s from the line: back on it after 2·4/g s, falling at 4 m/s.
    expect(descendingCrossing(0, 0, 1, 4, 0.5, 9.81, 0, out)).toBe(true);
    const t = 8 / 9.81;
    expect(out[1]).toBeCloseTo(t, 12);
    expect(out[0]).toBeCloseTo(t + 0.25 * t * t, 12);
    expect(out[3]).toBeCloseTo(-4, 12);
    // Already below the line and falling: no crossing ahead.
    expect(descendingCrossing(0, -0.1, 0, -1, 0, 9.81, 0, out)).toBe(false);
  });
});
