// The pattern finder's worker: runs the notation library's findPatterns off the page's thread and
// sends what it finds in batches, so the animation never waits on a search; an empty result comes
// with the filters that, relaxed alone, would find some (finderHint.ts). Protocol:
// finderMessages.ts. The page ends a search by terminating the worker.
import { findPatterns } from '../../siteswap/finder';
import { emptyFinderSentence, finderRelaxations } from '../../siteswap/finderHint';
import type { FoundPattern } from '../../siteswap/finder';
import type { FinderReply, FinderRequest } from './finderMessages';

/** The parts of a dedicated worker's global scope used here (the DOM lib types `self` as Window). */
interface WorkerScope {
  onmessage: ((event: MessageEvent<FinderRequest>) => void) | null;
  postMessage(message: FinderReply): void;
}

const scope = self as unknown as WorkerScope;
/** A batch goes out at this many patterns, or this many ms after the last one went. */
const BATCH_PATTERNS = 40;
const BATCH_MS = 100;

scope.onmessage = (event) => {
  const { query, listed } = event.data;
  let batch: FoundPattern[] = [];
  let count = 0;
  let sentAt = Date.now();
  const flush = () => {
    scope.postMessage({ type: 'batch', patterns: batch, count });
    batch = [];
    sentAt = Date.now();
  };
  const r = findPatterns(query, (p) => {
    count++;
    if (count <= listed) batch.push(p);
    if (batch.length >= BATCH_PATTERNS || Date.now() - sentAt >= BATCH_MS) flush();
  });
  if (r.problem) {
    scope.postMessage({ type: 'problem', message: r.problem });
    return;
  }
  flush();
  // Nothing found: which filter to relax (searched here, off the page's thread).
  const empty =
    r.count === 0 && r.stopped === null ? emptyFinderSentence(finderRelaxations(query)) : undefined;
  scope.postMessage({ type: 'done', count: r.count, stopped: r.stopped, empty });
};
