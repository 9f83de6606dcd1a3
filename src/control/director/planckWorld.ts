// The DirectorWorld over the real planck scene (src/sim) and the envs' observation builders and
// action mapping (src/env), so the policies see in the juggle exactly what they saw in training.
import type { Hand } from '../../siteswap/types';
import {
  createWorld,
  defaultJugglerDef,
  readyPose,
  type JugglerDef,
  type JugglerWorld,
} from '../../sim';
import type { SceneSnapshot } from '../../sim/snapshot';
import { applyAction } from '../../env/actions';
import {
  buildCatchObservation,
  buildThrowObservation,
  CATCH_OBS_SIZE,
  THROW_OBS_SIZE,
} from '../../env/observations';
import { ACTION_SIZE } from '../../env/actions';
import type { DirectorWorld, DirectorWorldEvent } from './world';

export class PlanckDirectorWorld implements DirectorWorld {
  readonly world: JugglerWorld;
  readonly dtS: number;
  readonly gravityMps2: number;
  readonly catchObsSize = CATCH_OBS_SIZE;
  readonly throwObsSize = THROW_OBS_SIZE;
  readonly actionSize = ACTION_SIZE;
  private readonly ready: Float64Array;
  private readonly scratch = new Float64Array(4);
  private readonly catchPoints: [number, number][];
  private readonly throwPoints: [number, number][];
  private snap: SceneSnapshot | undefined;

  constructor(def: JugglerDef = defaultJugglerDef()) {
    this.world = createWorld(def, { arms: 'both', ballCapacity: 16 });
    this.dtS = def.controlDtS;
    this.gravityMps2 = def.gravityMps2;
    this.ready = readyPose(def);
    for (const arm of [0, 1] as Hand[]) this.world.setArmState(arm, this.ready, [0, 0, 0]);
    const pt = (p: { x: number; y: number }): [number, number] => [p.x, p.y];
    this.catchPoints = [0, 1].map((a) => pt(this.world.nominalCatchPoint(a as Hand)));
    this.throwPoints = [0, 1].map((a) => pt(this.world.nominalThrowPoint(a as Hand)));
  }

  get timeS(): number {
    return this.world.timeS;
  }

  catchPointM(arm: Hand): [number, number] {
    return this.catchPoints[arm];
  }

  throwPointM(arm: Hand): [number, number] {
    return this.throwPoints[arm];
  }

  heldBall(arm: Hand): number | null {
    const id = this.world.getHeldBall(arm);
    return id < 0 ? null : id;
  }

  setCatching(arm: Hand, on: boolean): void {
    this.world.setCatchMode(arm, on);
  }

  release(arm: Hand) {
    const ball = this.world.releaseBall(arm);
    if (ball < 0) return null;
    this.world.getBallState(ball, this.scratch);
    const s = this.scratch;
    return {
      ball,
      positionM: [s[0], s[1]] as [number, number],
      velocityMps: [s[2], s[3]] as [number, number],
    };
  }

  setBallVelocity(ball: number, v: readonly [number, number]): void {
    this.world.setBallVelocity(ball, v[0], v[1]);
  }

  addBallInHand(arm: Hand): number {
    return this.world.addBallInHand(arm);
  }

  addBallInFlight(p: [number, number], v: [number, number]): number {
    return this.world.addBallInFlight(p[0], p[1], v[0], v[1]);
  }

  storeBall(ball: number): void {
    this.world.storeBall(ball);
  }

  ballPositionM(ball: number): [number, number] {
    this.world.getBallState(ball, this.scratch);
    return [this.scratch[0], this.scratch[1]];
  }

  setWind(windMps2: number): void {
    this.world.setWind(windMps2);
  }

  buildCatchObservation(arm: Hand, ball: number, out: Float32Array): void {
    buildCatchObservation(this.world, arm, ball, out);
  }

  buildThrowObservation(
    arm: Hand,
    ball: number,
    timeLeftS: number,
    wantedMps: readonly [number, number],
    out: Float32Array,
  ): void {
    buildThrowObservation(this.world, arm, ball, timeLeftS, wantedMps, out);
  }

  applyAction(arm: Hand, action: Float32Array): void {
    applyAction(this.world, arm, action);
  }

  holdReady(arm: Hand): void {
    this.world.setJointTargets(arm, this.ready);
  }

  step(): void {
    this.world.step();
  }

  drainEvents(): DirectorWorldEvent[] {
    const out: DirectorWorldEvent[] = [];
    for (const e of this.world.drainEvents()) {
      if (e.kind === 'release') continue;
      out.push({
        kind: e.kind,
        timeS: e.timeS,
        arm: e.arm,
        ball: e.ball,
        x: e.x,
        y: e.y,
        vx: e.vx,
        vy: e.vy,
        message: e.message,
      });
    }
    return out;
  }

  snapshot(): SceneSnapshot {
    // Reuse the typed arrays between frames (renderers read them each frame).
    this.snap = this.world.snapshot(this.snap);
    return this.snap;
  }
}
