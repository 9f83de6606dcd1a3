// A kinematic stand-in for the planck scene, to test the director's bookkeeping alone: hands are
// perfect (a release leaves at exactly the wanted velocity from the throw point; an empty catching
// hand catches a ball coming down through its catch height near its catch point). Test-only.
import type { DirectorWorld, DirectorWorldEvent } from '../../src/control/director/world';
import type { Policy } from '../../src/control/policy';
import type { Hand } from '../../src/siteswap/types';
import type { SceneSnapshot } from '../../src/sim/snapshot';

const CATCH_X_TOLERANCE_M = 0.15;

interface KBall {
  x: number;
  y: number;
  vx: number;
  vy: number;
  state: 'air' | 'held' | 'stored' | 'dropped';
  hand: Hand | null;
}

export class KinematicWorld implements DirectorWorld {
  timeS = 0;
  readonly dtS = 0.01;
  readonly gravityMps2 = 9.81;
  readonly catchObsSize = 2;
  readonly throwObsSize = 3;
  readonly actionSize = 3;
  wind = 0;
  /** Multiplies every release's vertical speed (1 = perfect), to provoke drops in tests. */
  releaseVyScale = 1;
  readonly balls: KBall[] = [];
  private readonly catching: [boolean, boolean] = [false, false];
  private readonly wanted: [[number, number], [number, number]] = [
    [0, 0],
    [0, 0],
  ];
  private events: DirectorWorldEvent[] = [];
  releases = 0;

  catchPointM(arm: Hand): [number, number] {
    return [arm === 0 ? -0.31 : 0.31, 1.01];
  }
  throwPointM(arm: Hand): [number, number] {
    return [arm === 0 ? -0.11 : 0.11, 1.01];
  }
  heldBall(arm: Hand): number | null {
    const i = this.balls.findIndex((b) => b.state === 'held' && b.hand === arm);
    return i < 0 ? null : i;
  }
  setCatching(arm: Hand, on: boolean): void {
    this.catching[arm] = on;
  }
  release(arm: Hand) {
    const id = this.heldBall(arm);
    if (id === null) return null;
    const b = this.balls[id];
    const [x, y] = this.throwPointM(arm);
    const [vx, vy] = this.wanted[arm];
    Object.assign(b, { x, y, vx, vy: vy * this.releaseVyScale, state: 'air', hand: null });
    this.releases++;
    return {
      ball: id,
      positionM: [x, y] as [number, number],
      velocityMps: [b.vx, b.vy] as [number, number],
    };
  }
  setBallVelocity(ball: number, v: readonly [number, number]): void {
    this.balls[ball].vx = v[0];
    this.balls[ball].vy = v[1];
  }
  addBallInHand(arm: Hand): number {
    const [x, y] = this.catchPointM(arm);
    this.balls.push({ x, y, vx: 0, vy: 0, state: 'held', hand: arm });
    return this.balls.length - 1;
  }
  addBallInFlight(p: [number, number], v: [number, number]): number {
    this.balls.push({ x: p[0], y: p[1], vx: v[0], vy: v[1], state: 'air', hand: null });
    return this.balls.length - 1;
  }
  storeBall(ball: number): void {
    this.balls[ball].state = 'stored';
    this.balls[ball].hand = null;
  }
  ballPositionM(ball: number): [number, number] {
    return [this.balls[ball].x, this.balls[ball].y];
  }
  setWind(w: number): void {
    this.wind = w;
  }
  buildCatchObservation(_arm: Hand, ball: number, out: Float32Array): void {
    out[0] = this.balls[ball].x;
    out[1] = this.balls[ball].y;
  }
  buildThrowObservation(
    arm: Hand,
    _ball: number,
    timeLeftS: number,
    wanted: readonly [number, number],
    out: Float32Array,
  ): void {
    this.wanted[arm] = [wanted[0], wanted[1]];
    out[0] = timeLeftS;
    out[1] = wanted[0];
    out[2] = wanted[1];
  }
  applyAction(): void {}
  holdReady(): void {}
  step(): void {
    const dt = this.dtS;
    this.timeS += dt;
    this.balls.forEach((b, id) => {
      if (b.state !== 'air') return;
      const y0 = b.y;
      b.x += b.vx * dt + 0.5 * this.wind * dt * dt;
      b.y += b.vy * dt - 0.5 * this.gravityMps2 * dt * dt;
      b.vx += this.wind * dt;
      b.vy -= this.gravityMps2 * dt;
      for (const arm of [0, 1] as Hand[]) {
        // The hand reaches anywhere between its throw and catch points (plus a tolerance).
        const [cx, cy] = this.catchPointM(arm);
        const tx = this.throwPointM(arm)[0];
        const inReach =
          b.x > Math.min(cx, tx) - CATCH_X_TOLERANCE_M &&
          b.x < Math.max(cx, tx) + CATCH_X_TOLERANCE_M;
        if (
          this.catching[arm] &&
          this.heldBall(arm) === null &&
          b.vy < 0 &&
          y0 >= cy &&
          b.y < cy &&
          inReach
        ) {
          b.state = 'held';
          b.hand = arm;
          this.events.push({
            kind: 'catch',
            timeS: this.timeS,
            arm,
            ball: id,
            ...this.pose(b),
            message: '',
          });
          return;
        }
      }
      if (b.y < 0) {
        b.state = 'dropped';
        this.events.push({
          kind: 'drop',
          timeS: this.timeS,
          ball: id,
          ...this.pose(b),
          message: 'floor',
        });
      }
    });
  }
  private pose(b: KBall) {
    return { x: b.x, y: b.y, vx: b.vx, vy: b.vy };
  }
  drainEvents(): DirectorWorldEvent[] {
    const e = this.events;
    this.events = [];
    return e;
  }
  snapshot(): SceneSnapshot {
    return {
      timeS: this.timeS,
      armPointsPerArm: 0,
      armPoints: new Float32Array(0),
      torso: new Float32Array(0),
      headCentre: new Float32Array(2),
      headRadiusM: 0,
      ballCount: this.balls.length,
      ballRadiusM: 0.0335,
      balls: new Float32Array(this.balls.flatMap((b) => [b.x, b.y, b.vx, b.vy])),
      ballState: new Uint8Array(this.balls.length),
    };
  }
}

/** A policy that answers zeros (the kinematic world ignores actions). */
export function zeroPolicy(role: 'catch' | 'throw', obsSize: number): Policy {
  return {
    name: `zero:${role}`,
    role,
    obsSize,
    actionSize: 3,
    act: async (_obs, batch) => new Float32Array(batch * 3),
  };
}
