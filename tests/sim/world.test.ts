// The planck juggler world: catches, releases, drops, wind, storing, faults and the snapshot.
import { describe, expect, it } from 'vitest';
import {
  BALL_AIRBORNE,
  BALL_DROPPED,
  BALL_HELD_LEFT,
  BALL_HELD_RIGHT,
  BALL_STORED,
  createWorld,
  defaultJugglerDef,
  readyPose,
  validateJugglerDef,
  type WorldEvent,
} from '../../src/sim';
import type { Hand } from '../../src/siteswap/types';

const def = defaultJugglerDef();

function handPos(w: ReturnType<typeof createWorld>, arm: Hand): [number, number] {
  const out = new Float64Array(2);
  w.getHandPosition(arm, out);
  return [out[0], out[1]];
}

describe('JugglerWorld', () => {
  it('rejects an invalid def with a message naming the field', () => {
    const bad = defaultJugglerDef();
    bad.joints[1].lowerRad = 3;
    expect(validateJugglerDef(bad)[0]).toMatch(/joints\[1\] \(elbow\)/);
    expect(() => createWorld(bad)).toThrow(/invalid JugglerDef/);
  });

  it('holds the ready pose against gravity (servo has no steady-state error)', () => {
    const w = createWorld(def);
    const ready = readyPose(def);
    for (const arm of [0, 1] as const) w.setArmState(arm, ready, [0, 0, 0]);
    for (let i = 0; i < 200; i++) w.step();
    const q = new Float64Array(3);
    for (const arm of [0, 1] as const) {
      w.getJointAngles(arm, q);
      for (let k = 0; k < 3; k++) expect(Math.abs(q[k] - ready[k])).toBeLessThan(0.01);
    }
    // The palm sits at the nominal catch point, mirrored for the left arm.
    for (const arm of [0, 1] as const) {
      const [x, y] = handPos(w, arm);
      const c = w.nominalCatchPoint(arm);
      expect(Math.hypot(x - c.x, y - c.y)).toBeLessThan(0.01);
    }
    expect(w.nominalCatchPoint(0).x).toBeCloseTo(-w.nominalCatchPoint(1).x, 12);
  });

  it('catches a ball passing the palm only in catch mode, and holds it in the palm', () => {
    for (const mode of [false, true]) {
      const w = createWorld(def);
      w.setArmState(0, readyPose(def), [0, 0, 0]);
      w.setCatchMode(0, mode);
      const [px, py] = handPos(w, 0);
      // Dropped from 0.5 m above the palm: crosses it after ~0.32 s at ~3.1 m/s.
      const id = w.addBallInFlight(px, py + 0.5, 0, 0);
      const events: WorldEvent[] = [];
      for (let i = 0; i < 40; i++) {
        w.step();
        events.push(...w.drainEvents());
      }
      const caught = events.filter((e) => e.kind === 'catch');
      if (!mode) {
        expect(caught).toHaveLength(0);
        expect(w.getBallStatus(id)).toBe(BALL_AIRBORNE);
        continue;
      }
      expect(caught).toHaveLength(1);
      expect(caught[0]).toMatchObject({ arm: 0, ball: id });
      expect(caught[0].vy).toBeLessThan(-2.5);
      expect(w.getHeldBall(0)).toBe(id);
      expect(w.getBallStatus(id)).toBe(BALL_HELD_RIGHT);
      const b = new Float64Array(4);
      w.getBallState(id, b);
      const [hx, hy] = handPos(w, 0);
      expect(Math.hypot(b[0] - hx, b[1] - hy)).toBeLessThan(1e-9);
    }
  });

  it('releases with the palm velocity and does not recatch its own ball at once', () => {
    const w = createWorld(def);
    w.setArmState(0, readyPose(def), [0, 0, 0]);
    const id = w.addBallInHand(0);
    // Swing the forearm up (elbow flexion) for a few steps, then release.
    w.setJointTargets(0, [readyPose(def)[0], 2.6, 0.5]);
    for (let i = 0; i < 4; i++) w.step();
    const v = new Float64Array(2);
    w.getHandVelocity(0, v);
    w.setCatchMode(0, true);
    expect(w.releaseBall(0)).toBe(id);
    const rel = w.drainEvents();
    expect(rel).toHaveLength(1);
    expect(rel[0]).toMatchObject({ kind: 'release', arm: 0, ball: id });
    expect(rel[0].vx).toBe(v[0]);
    expect(rel[0].vy).toBe(v[1]);
    expect(Math.hypot(v[0], v[1])).toBeGreaterThan(1);
    w.step();
    expect(w.drainEvents().filter((e) => e.kind === 'catch')).toHaveLength(0);
    expect(w.getBallStatus(id)).toBe(BALL_AIRBORNE);
    expect(w.releaseBall(0)).toBe(-1);
  });

  it('flies balls exactly under gravity and wind, and drops them at the floor', () => {
    const w = createWorld(def);
    const id = w.addBallInFlight(0, 2, 1, 3);
    w.setWind(0.5);
    const steps = 37;
    for (let i = 0; i < steps; i++) w.step();
    const t = steps * def.controlDtS;
    const b = new Float64Array(4);
    w.getBallState(id, b);
    expect(b[0]).toBeCloseTo(0 + 1 * t + 0.5 * 0.5 * t * t, 12);
    expect(b[1]).toBeCloseTo(2 + 3 * t - 0.5 * 9.81 * t * t, 12);
    expect(b[2]).toBeCloseTo(1 + 0.5 * t, 12);
    // Keep flying until it lands (~1.1 s in all).
    const drops: WorldEvent[] = [];
    for (let i = 0; i < 200 && drops.length === 0; i++) {
      w.step();
      drops.push(...w.drainEvents().filter((e) => e.kind === 'drop'));
    }
    expect(drops).toHaveLength(1);
    expect(drops[0].message).toMatch(/hit the floor/);
    expect(w.getBallStatus(id)).toBe(BALL_DROPPED);
  });

  it('reports a ball leaving the side bounds as a drop', () => {
    const w = createWorld(def);
    w.addBallInFlight(3.95, 1.5, 5, 0);
    w.step();
    w.step();
    const ev = w.drainEvents();
    expect(ev.map((e) => e.kind)).toEqual(['drop']);
    expect(ev[0].message).toMatch(/left the bounds/);
  });

  it('stores a held ball without a drop and frees the hand', () => {
    const w = createWorld(def);
    const id = w.addBallInHand(1);
    expect(w.getBallStatus(id)).toBe(BALL_HELD_LEFT);
    expect(() => w.addBallInHand(1)).toThrow(/already holds/);
    w.storeBall(id);
    expect(w.getBallStatus(id)).toBe(BALL_STORED);
    expect(w.getHeldBall(1)).toBe(-1);
    for (let i = 0; i < 100; i++) w.step();
    expect(w.drainEvents()).toHaveLength(0);
    expect(() => w.storeBall(99)).toThrow(/no ball with id 99/);
  });

  it('detects a blow-up, reports it once, flags it and stops moving', () => {
    const w = createWorld(def);
    w.setArmState(0, readyPose(def), [NaN, 0, 0]);
    w.step();
    const ev = w.drainEvents();
    expect(ev).toHaveLength(1);
    expect(ev[0].kind).toBe('nan');
    expect(ev[0].message).toMatch(/blew up/);
    expect(w.faulted).toBe(true);
    const t = w.timeS;
    w.step();
    expect(w.timeS).toBe(t);
    expect(w.drainEvents()).toHaveLength(0);
    expect(w.snapshot().fault).toMatch(/non-finite/);
  });

  it('fills the snapshot: arm points from the shoulder out, balls with states', () => {
    const w = createWorld(def);
    w.addBallInHand(0);
    w.addBallInFlight(0.1, 2, 0, 0);
    const snap = w.snapshot();
    expect(snap.armPointsPerArm).toBe(4);
    expect(snap.armPoints).toHaveLength(16);
    expect(snap.armPoints[0]).toBeCloseTo(-def.shoulderHalfWidthM, 6);
    expect(snap.armPoints[8]).toBeCloseTo(def.shoulderHalfWidthM, 6);
    expect(snap.ballCount).toBe(2);
    expect(Array.from(snap.ballState)).toEqual([BALL_HELD_RIGHT, BALL_AIRBORNE]);
    expect(snap.fault).toBeUndefined();
    // Reusing the snapshot keeps its arrays.
    w.step();
    const again = w.snapshot(snap);
    expect(again.armPoints).toBe(snap.armPoints);
    expect(again.timeS).toBeCloseTo(0.01, 12);
  });
});
