// The director's books: the counts of throws, catches and drops, the first drop and its diagnosis,
// and the error sums behind SessionStats (release velocity, catch height, the throw's handover).
import type { SessionStats } from '../session';
import type { DropDiagnosis } from '../verdictDiagnosis';

interface ErrorSum {
  sum: number;
  n: number;
  max: number;
}

function emptyError(): ErrorSum {
  return { sum: 0, n: 0, max: 0 };
}

function addError(e: ErrorSum, x: number): void {
  e.sum += x;
  e.n++;
  e.max = Math.max(e.max, x);
}

function mean(e: ErrorSum): number {
  return e.n === 0 ? 0 : e.sum / e.n;
}

/** |v − target| / |wanted|: a release velocity's error relative to the wanted speed. */
function relativeError(
  v: readonly [number, number],
  target: readonly [number, number],
  wanted: readonly [number, number],
): number {
  return (
    Math.hypot(v[0] - target[0], v[1] - target[1]) /
    Math.max(1e-6, Math.hypot(wanted[0], wanted[1]))
  );
}

export class DirectorBooks {
  private catches = 0;
  private throws = 0;
  private drops = 0;
  private firstDropAt: number | null = null;
  private firstDrop: DropDiagnosis | null = null;
  private readonly throwError = emptyError();
  private readonly throwAimedError = emptyError();
  private readonly catchError = emptyError();
  private readonly handover = emptyError();
  private handoversInside = 0;

  /**
   * A release: its velocity against the wanted one (from the throw point) and against `aimedMps`,
   * what lands on the aim point from where the ball actually left.
   */
  recordThrow(
    achievedMps: readonly [number, number],
    wantedMps: readonly [number, number],
    aimedMps: readonly [number, number],
  ): void {
    this.throws++;
    addError(this.throwError, relativeError(achievedMps, wantedMps, wantedMps));
    addError(this.throwAimedError, relativeError(achievedMps, aimedMps, wantedMps));
  }

  /** A catch, `heightErrorM` from the catch point's height. */
  recordCatch(heightErrorM: number): void {
    this.catches++;
    addError(this.catchError, heightErrorM);
  }

  /** A drop at `timeS`; the first one's diagnosis is kept. */
  recordDrop(timeS: number, diagnosis: DropDiagnosis): void {
    this.drops++;
    if (this.firstDropAt === null) {
      this.firstDropAt = timeS;
      this.firstDrop = diagnosis;
    }
  }

  /** A throw begins: how far its start is from the throw env's starts (0: inside them). */
  recordHandover(distance: number): void {
    addError(this.handover, distance);
    if (distance === 0) this.handoversInside++;
  }

  /** The first drop's diagnosis (null while none). */
  firstDropDiagnosis(): DropDiagnosis | null {
    return this.firstDrop;
  }

  stats(simSeconds: number): SessionStats {
    return {
      simSeconds,
      catches: this.catches,
      throws: this.throws,
      drops: this.drops,
      firstDropAt: this.firstDropAt,
      throwVelocityError: { mean: mean(this.throwError), max: this.throwError.max },
      throwAimedError: { mean: mean(this.throwAimedError), max: this.throwAimedError.max },
      catchHeightError: { mean: mean(this.catchError), max: this.catchError.max },
      handoverDistance: {
        mean: mean(this.handover),
        max: this.handover.max,
        inside: this.handover.n === 0 ? 0 : this.handoversInside / this.handover.n,
      },
    };
  }
}
