// Ball colours by orbit: each ball takes the colour of the orbit of its latest throw (the director's
// throw events name the ball, hand and value). Balls not yet thrown keep a per-index colour.
import type { SessionEvent } from '../../control/session';
import type { Schedule } from '../../siteswap/types';
import { orbitColour, orbitOfThrow, throwOrbits } from './orbits';

/** Colour of a ball whose throw is outside the pattern (start-up or transition throws). */
const OFF_PATTERN_COLOUR = 0x444444;

export class BallColours {
  private schedule: Schedule | null = null;
  private orbits: number[] = [];
  private readonly colours: number[] = [];

  setSchedule(schedule: Schedule | null): void {
    this.schedule = schedule;
    this.orbits = schedule ? throwOrbits(schedule) : [];
  }

  /** Update from the session's drained events. */
  observe(events: readonly SessionEvent[]): void {
    if (!this.schedule) return;
    for (const e of events) {
      if (e.kind !== 'throw' || e.ball === undefined) continue;
      const orbit = orbitOfThrow(this.schedule, this.orbits, e.hand, e.value);
      this.colours[e.ball] = orbit < 0 ? OFF_PATTERN_COLOUR : orbitColour(orbit);
    }
  }

  /** Colours for `ballCount` balls (0xRRGGBB). */
  forBalls(ballCount: number): readonly number[] {
    for (let i = 0; i < ballCount; i++)
      if (this.colours[i] === undefined) this.colours[i] = orbitColour(i);
    return this.colours;
  }

  reset(): void {
    this.colours.length = 0;
  }
}
