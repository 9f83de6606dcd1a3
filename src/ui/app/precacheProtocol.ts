// What the page (src/ui/app/offline.ts) and the service worker (src/ui/app/sw.ts) share: the
// question "is the precache whole?", its answer, and how a URL maps to its precache entry.

/** The type of the page's question and of the worker's answers. */
export const STATUS_MESSAGE = 'cascade-precache-status';

/**
 * The page posts `{ type: STATUS_MESSAGE }` to its controlling worker with a port; the worker
 * answers on it, and once more after trying to fetch what was missing (`repaired`).
 */
export interface PrecacheStatus {
  type: typeof STATUS_MESSAGE;
  /** Every precached URL, absolute. */
  urls: string[];
  /** Those not in the worker's cache, or there but not valid. */
  missing: string[];
  repaired: boolean;
}

/** A URL's precache key: no query (pages take their settings from it); a folder is its index.html. */
export function precacheKey(url: string): string {
  const u = new URL(url);
  u.search = '';
  u.hash = '';
  if (u.pathname.endsWith('/')) u.pathname += 'index.html';
  return u.href;
}
