// The live figures of the pattern juggled now, not of the whole session: throws, catches, drops
// (first at) and the relative throw-velocity error counted from the latest pattern change (a
// switch, a ball added or removed), so a switch from 9 to 3 does not show 9's misses under 3.
// The session's books add up over its life (src/control/director/books.ts); this keeps its own
// from the session's events (one per throw, catch and drop) with the same error (|v − v̄| / |v̄|).
// No DOM.
import type { SessionEvent } from '../../control/session';

export interface PatternFigures {
  throws: number;
  catches: number;
  drops: number;
  /** Simulated time of the pattern's first drop, s (session time), or null. */
  firstDropAt: number | null;
  throwVelocityError: { mean: number; max: number };
}

export class PatternStats {
  private throws = 0;
  private catches = 0;
  private drops = 0;
  private firstDropAt: number | null = null;
  private errorSum = 0;
  private errorCount = 0;
  private errorMax = 0;

  /** A pattern begins now (a fresh session, or a change in the running one). */
  begin(): void {
    this.throws = 0;
    this.catches = 0;
    this.drops = 0;
    this.firstDropAt = null;
    this.errorSum = 0;
    this.errorCount = 0;
    this.errorMax = 0;
  }

  /** One session event (every one, in order): throws carry their velocities, drops their time. */
  event(e: SessionEvent): void {
    if (e.kind === 'throw') this.throws++;
    if (e.kind === 'catch') this.catches++;
    if (e.kind === 'drop') this.drops++;
    if (e.kind === 'throw' && e.wanted && e.achieved) {
      const [wx, wy] = e.wanted;
      const err =
        Math.hypot(e.achieved[0] - wx, e.achieved[1] - wy) / Math.max(1e-6, Math.hypot(wx, wy));
      this.errorSum += err;
      this.errorCount++;
      this.errorMax = Math.max(this.errorMax, err);
    }
    if (e.kind === 'drop' && this.firstDropAt === null) this.firstDropAt = e.timeS;
  }

  /** The pattern's figures so far. */
  figures(): PatternFigures {
    return {
      throws: this.throws,
      catches: this.catches,
      drops: this.drops,
      firstDropAt: this.firstDropAt,
      throwVelocityError: {
        mean: this.errorCount === 0 ? 0 : this.errorSum / this.errorCount,
        max: this.errorMax,
      },
    };
  }
}
