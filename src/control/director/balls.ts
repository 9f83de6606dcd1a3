// The balls of a juggle as the director books them: each ball's status, the hand it is in or flies
// to and the beat it is next thrown on, and the balls still to be fed in (at the start, or added).
import type { Hand } from '../../siteswap/types';
import type { ThrowRecord } from '../verdictDiagnosis';

export type BallStatus = 'pending' | 'air' | 'held' | 'stored' | 'dropped';

export interface BallBook {
  id: number;
  status: BallStatus;
  /** Hand holding it (held) or the hand it flies to (air). */
  hand: Hand;
  /** Beat at which it is next thrown. */
  dueBeat: number;
  /** Expected catch time when airborne, s. */
  catchTimeS: number;
  last?: ThrowRecord;
}

/** A ball to enter the scene at `spawnTimeS` along a virtual throw (`record`), mid-flight. */
export interface PendingFeed {
  spawnTimeS: number;
  positionM: [number, number];
  velocityMps: [number, number];
  record: ThrowRecord;
}

export class BallsInPlay {
  /** Every ball in the scene, by world id, in the order they entered. */
  private readonly books = new Map<number, BallBook>();
  /** Balls still to enter, soonest first (spawned ones leave this list). */
  readonly feeds: PendingFeed[] = [];

  get(id: number): BallBook | undefined {
    return this.books.get(id);
  }

  add(book: BallBook): void {
    this.books.set(book.id, book);
  }

  all(): IterableIterator<BallBook> {
    return this.books.values();
  }

  queueFeed(feed: PendingFeed): void {
    this.feeds.push(feed);
    this.feeds.sort((a, b) => a.spawnTimeS - b.spawnTimeS);
  }

  /** Takes the soonest feed off the list if it is due by `nowS`. */
  takeDueFeed(nowS: number): PendingFeed | undefined {
    if (this.feeds.length > 0 && this.feeds[0].spawnTimeS <= nowS + 1e-9) return this.feeds.shift();
    return undefined;
  }

  /** Takes a feed off the list; false when it is not there (its ball has entered). */
  cancelFeed(feed: PendingFeed): boolean {
    const i = this.feeds.indexOf(feed);
    if (i < 0) return false;
    this.feeds.splice(i, 1);
    return true;
  }

  /** Takes every feed off the list (a fresh start). */
  clearFeeds(): void {
    this.feeds.length = 0;
  }

  /** The airborne ball due to `hand` soonest, or null. */
  incomingFor(hand: Hand): BallBook | null {
    let best: BallBook | null = null;
    for (const b of this.books.values())
      if (b.status === 'air' && b.hand === hand && (!best || b.catchTimeS < best.catchTimeS))
        best = b;
    return best;
  }

  /** Balls on stage: held or in the air (not those still waiting to be fed in). */
  liveCount(): number {
    let n = 0;
    for (const b of this.books.values()) if (b.status === 'air' || b.status === 'held') n++;
    return n;
  }
}
