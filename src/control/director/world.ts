// What the director needs from a simulated world: the two-arm planck scene (through an adapter over
// src/sim and src/env) or, in tests, a kinematic stand-in. World frame: metres, y up, +x = left.
import type { Hand } from '../../siteswap/types';
import type { SceneSnapshot } from '../../sim/snapshot';

export interface DirectorWorldEvent {
  kind: 'catch' | 'drop' | 'nan';
  timeS: number;
  arm?: Hand;
  ball?: number;
  /** Ball position and velocity at the event, m and m/s. */
  x: number;
  y: number;
  vx: number;
  vy: number;
  message: string;
}

export interface DirectorWorld {
  /** Simulated time, s. */
  readonly timeS: number;
  /** Control step, s (10 ms). */
  readonly dtS: number;
  readonly gravityMps2: number;
  readonly catchObsSize: number;
  readonly throwObsSize: number;
  readonly actionSize: number;
  /** Nominal catch and release points of an arm, world frame. */
  catchPointM(arm: Hand): [number, number];
  throwPointM(arm: Hand): [number, number];
  /** The ball an arm holds, or null. */
  heldBall(arm: Hand): number | null;
  /** An empty hand catches only in catch mode. */
  setCatching(arm: Hand, on: boolean): void;
  /** Releases the held ball now (between steps); null if the hand is empty. */
  release(
    arm: Hand,
  ): { ball: number; positionM: [number, number]; velocityMps: [number, number] } | null;
  /** Sets a ball's velocity just after its release (the juggler's execution noise). */
  setBallVelocity(ball: number, velocityMps: readonly [number, number]): void;
  /** A new ball held by `arm`; returns its id. */
  addBallInHand(arm: Hand): number;
  /** A new airborne ball; returns its id. */
  addBallInFlight(positionM: [number, number], velocityMps: [number, number]): number;
  /** Puts a held ball away (not a drop). */
  storeBall(ball: number): void;
  ballPositionM(ball: number): [number, number];
  setWind(windMps2: number): void;
  /** Observation builders and action mapping of the envs, so policies see what they trained on. */
  buildCatchObservation(arm: Hand, ball: number, out: Float32Array): void;
  buildThrowObservation(
    arm: Hand,
    ball: number,
    timeLeftS: number,
    wantedMps: readonly [number, number],
    out: Float32Array,
  ): void;
  applyAction(arm: Hand, action: Float32Array): void;
  /** Holds an arm still at its catch point when it has nothing to catch or throw. */
  holdReady(arm: Hand): void;
  /** One 10 ms control step. */
  step(): void;
  drainEvents(): DirectorWorldEvent[];
  snapshot(): SceneSnapshot;
}
