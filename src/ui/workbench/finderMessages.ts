// Messages between the finder panel (finderPanel.ts) and its worker (finderWorker.ts): one query
// in; batches of patterns, then one final word (done, or the query's problem) out.
import type { FinderQuery, FoundPattern } from '../../siteswap/finder';

/** `listed`: patterns sent at most; past them, batches carry the count alone. */
export type FinderRequest = { type: 'find'; query: FinderQuery; listed: number };

export type FinderReply =
  | { type: 'batch'; patterns: FoundPattern[]; count: number }
  | {
      type: 'done';
      count: number;
      stopped: 'limit' | 'nodes' | null;
      /** With no result: the sentence naming the filters that, relaxed alone, would find some. */
      empty?: string;
    }
  | { type: 'problem'; message: string };
