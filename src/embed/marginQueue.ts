// The page's margin runs, one after another: each <cascade-juggler> measures its noise margin in a
// worker, and 24 elements starting 24 workers at once starved the page's own thread (a docs page of
// demos drew a frame every few seconds). Runs wait for a free slot; one cancelled while waiting
// never starts. DOM-free: it only orders the starts.
import type { FeasibilityOutcome, FeasibilityRun } from '../ui/runtime/feasibilityPool';

/** Margin runs at once on a page (each is one worker). */
export const MARGIN_RUNS_AT_ONCE = 1;

export class MarginQueue {
  private active = 0;
  private readonly waiting: (() => void)[] = [];

  constructor(private readonly limit = MARGIN_RUNS_AT_ONCE) {}

  /** Runs waiting for a slot now. */
  get queued(): number {
    return this.waiting.length;
  }

  /** `start` is called when a slot is free; the run returned stands for it from now on. */
  run(start: () => FeasibilityRun): FeasibilityRun {
    let inner: FeasibilityRun | null = null;
    let cancelled = false;
    let settle: (o: FeasibilityOutcome) => void = () => {};
    const result = new Promise<FeasibilityOutcome>((ok) => (settle = ok));
    const begin = (): void => {
      this.active++;
      inner = start();
      void inner.result.then((o) => {
        this.active--;
        this.next();
        settle(o);
      });
    };
    if (this.active < this.limit) begin();
    else this.waiting.push(begin);
    return {
      result,
      cancel: () => {
        if (cancelled) return;
        cancelled = true;
        if (inner) {
          inner.cancel();
          return;
        }
        const i = this.waiting.indexOf(begin);
        if (i >= 0) this.waiting.splice(i, 1);
        settle({ kind: 'cancelled' });
      },
    };
  }

  private next(): void {
    while (this.active < this.limit && this.waiting.length > 0) this.waiting.shift()!();
  }
}

/** The one queue of the page's elements. */
export const pageMarginQueue = new MarginQueue();
