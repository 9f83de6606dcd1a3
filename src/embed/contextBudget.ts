// How many WebGL contexts the page's <cascade-juggler> elements may hold at once. A browser keeps
// only so many per page (Chromium 16, fewer on phones) and silently kills the oldest beyond that,
// which left a docs page of 24 demos with 8 blank; an element that gets no lease draws flat instead
// (src/view/flatView.ts) and says so. A context the browser took anyway lowers the budget to what
// the page evidently holds. DOM-free: the element asks, the budget counts.

/** Contexts for elements at first: Chromium's 16 less a few for the page's own uses. */
export const DEFAULT_CONTEXT_BUDGET = 12;

export interface ContextLease {
  /** Gives the context back (the element was restarted or removed); idempotent. */
  release(): void;
  /** The browser took this context anyway: release it and hold the page to fewer. */
  lost(): void;
}

export class ContextBudget {
  private held = 0;

  constructor(private limit = DEFAULT_CONTEXT_BUDGET) {}

  /** Contexts held now. */
  get inUse(): number {
    return this.held;
  }

  /** Contexts the elements may hold at once now. */
  get capacity(): number {
    return this.limit;
  }

  /** A lease on one context, or null when the page holds as many as it may. */
  acquire(): ContextLease | null {
    if (this.held >= this.limit) return null;
    this.held++;
    let live = true;
    const release = (): void => {
      if (!live) return;
      live = false;
      this.held--;
    };
    return {
      release,
      lost: () => {
        if (!live) return;
        // The browser's own limit was reached with `held` contexts: keep below it from now on.
        this.limit = Math.max(0, Math.min(this.limit, this.held - 1));
        release();
      },
    };
  }
}

/** The one budget shared by every element on the page. */
export const pageContextBudget = new ContextBudget();
