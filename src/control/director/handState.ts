// What the director keeps for each hand between control steps: the throw it still owes (late or
// deferred), what it does with a ball it catches, since when it holds its ball, its early releases,
// whether it was in throw mode, and its last look-up of the next planned throw.
import type { PlannedThrow } from './plan';

/** A throw whose ball is still in the air on its beat: thrown as soon as it is caught. */
export interface LateThrow {
  entry: PlannedThrow;
  /** Give up waiting for the ball after this time, s. */
  giveUpS: number;
  /** Set once caught: the release time, s. */
  releaseS: number | null;
}

/** The hand's next planned throw from a beat on, valid while the plan has this version. */
export interface NextEntryCache {
  version: number;
  fromBeat: number;
  entry: PlannedThrow | null;
}

export interface HandState {
  /** A late catch's throw, waiting for the ball (or for its release once caught). */
  late: LateThrow | null;
  /** A throw whose beat has been executed but whose (noisy, late) release is still ahead. */
  deferred: PlannedThrow | null;
  /** Put the ball away as soon as it is caught (a store whose ball came late). */
  storeOnCatch: boolean;
  /** When the hand caught the ball it holds, s (-Infinity: from the start; null: empty). */
  heldSinceS: number | null;
  /** Beats whose throw this hand has already released ahead of the beat (early 1s). */
  readonly releasedEarly: Set<number>;
  /** Whether the hand was in throw mode on the previous control step (a throw begins after not). */
  wasThrowing: boolean;
  /** The last look-up of the hand's next planned throw. */
  nextEntry: NextEntryCache | null;
}

function emptyHandState(): HandState {
  return {
    late: null,
    deferred: null,
    storeOnCatch: false,
    heldSinceS: null,
    releasedEarly: new Set(),
    wasThrowing: false,
    nextEntry: null,
  };
}

/** Back to the state of an empty hand at the start of a juggle (a fresh start after drops). */
export function clearHandState(h: HandState): void {
  Object.assign(h, { ...emptyHandState(), releasedEarly: h.releasedEarly });
  h.releasedEarly.clear();
}

/** The state of both hands, indexed by `Hand` (0 right, 1 left), as at the start of a juggle. */
export function createHandStates(): readonly [HandState, HandState] {
  return [emptyHandState(), emptyHandState()];
}
