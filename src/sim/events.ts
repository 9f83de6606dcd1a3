// Events the world records during a step (catches, releases, drops, numerical faults).
// Checks only record; the world changes (attach, detach) between planck steps. Drained by callers.
import type { Hand } from '../siteswap/types';

export type WorldEventKind = 'catch' | 'release' | 'drop' | 'nan';

export interface WorldEvent {
  kind: WorldEventKind;
  /** Simulated time at the end of the step in which it happened, seconds. */
  timeS: number;
  /** The arm that caught or released (absent for drops and faults). */
  arm?: Hand;
  /** The ball concerned (absent for a fault not tied to a ball). */
  ball?: number;
  /** Ball position and velocity at the event (world frame, m and m/s). */
  x: number;
  y: number;
  vx: number;
  vy: number;
  /** Human-readable detail: why a drop, what blew up. */
  message: string;
}
