// Offline use: in the built app, registers the service worker (src/ui/app/sw.ts, built to sw.js)
// and says in #offline-status whether the app works offline, asking the worker whether its
// precache is whole and holds this page's own files. A new version's worker takes over at once and
// the page reloads onto it (policy: docs/app.md, "Offline"). The dev server registers nothing.
/// <reference types="vite/client" />
import { byId } from '../widgets/dom';
import { precacheKey, STATUS_MESSAGE, type PrecacheStatus } from './precacheProtocol';

const READY_TEXT = 'works offline';
/** How long the page waits for the worker's answer (a worker of an older build never answers). */
const ANSWER_TIMEOUT_MS = 10_000;
/** How many missing files the tooltip names. */
const NAMED_MISSING = 5;

type OfflineState = 'pending' | 'ready' | 'incomplete' | 'failed';

export function registerOffline(): void {
  if (!import.meta.env.PROD || !('serviceWorker' in navigator)) return;
  const container = navigator.serviceWorker;
  const status = byId('offline-status');
  const show = (state: OfflineState, text: string, title = ''): void => {
    status.textContent = text;
    status.title = title;
    status.dataset.offline = state;
  };

  const report = (answer: PrecacheStatus): void => {
    const listed = new Set(answer.urls);
    const missing = new Set(answer.missing);
    // The worker's list might lack this page's own files: offline the page would not start.
    for (const url of pageFiles()) if (!listed.has(url)) missing.add(url);
    if (missing.size === 0) {
      show('ready', READY_TEXT);
      return;
    }
    const paths = [...missing].map((u) => new URL(u).pathname);
    const more = paths.length > NAMED_MISSING ? ` and ${paths.length - NAMED_MISSING} more` : '';
    show(
      'incomplete',
      `offline use not ready: ${missing.size} ${missing.size === 1 ? 'file' : 'files'} missing`,
      `Not stored for offline use: ${paths.slice(0, NAMED_MISSING).join(', ')}${more}.` +
        (answer.missing.length > 0 && !answer.repaired ? ' Fetching them now.' : ''),
    );
  };

  // Ask the controlling worker; it answers, and again once it has fetched what was missing.
  const check = (): void => {
    const controller = container.controller;
    if (!controller) return;
    const channel = new MessageChannel();
    const timer = setTimeout(
      () => show('incomplete', 'offline use not ready', 'The service worker did not answer.'),
      ANSWER_TIMEOUT_MS,
    );
    channel.port1.onmessage = (event: MessageEvent<PrecacheStatus>) => {
      clearTimeout(timer);
      if (event.data?.type === STATUS_MESSAGE) report(event.data);
    };
    controller.postMessage({ type: STATUS_MESSAGE }, [channel.port2]);
  };

  // A new version's worker taking over a page an older one served: reload onto it, once. A first
  // install also takes over (clientsClaim), but that page is already the current version.
  const hadController = container.controller !== null;
  let reloading = false;
  container.addEventListener('controllerchange', () => {
    if (!hadController) {
      check();
      return;
    }
    if (reloading) return;
    reloading = true;
    window.location.reload();
  });

  if (hadController) check();
  else show('pending', 'preparing offline use…');

  container.register('./sw.js', { scope: './' }).then(
    (registration: ServiceWorkerRegistration | undefined) => {
      // A browser that blocks service workers (a policy, an automation setting) may answer
      // without a registration.
      if (!registration) {
        show(
          'failed',
          'offline use unavailable',
          'This browser did not register the service worker.',
        );
        return;
      }
      // Watch each new worker's install, also one begun before this page listened.
      const watched = new WeakSet<ServiceWorker>();
      const watch = (installing: ServiceWorker | null): void => {
        if (!installing || watched.has(installing)) return;
        watched.add(installing);
        installing.addEventListener('statechange', () => {
          if (installing.state !== 'redundant' || reloading) return;
          // The install failed (a file missing or wrong on the server): the worker in charge stays.
          if (hadController) {
            status.dataset.update = 'failed';
            status.title =
              'A new version could not be stored for offline use; this version stays in use.';
          } else
            show(
              'failed',
              'offline use unavailable',
              'The files for offline use could not be stored (one was missing or wrong on the server); the next visit tries again.',
            );
        });
      };
      watch(registration.installing);
      registration.addEventListener('updatefound', () => watch(registration.installing));
      // Ask for a new version on every load (the browser's own check may wait after a recent
      // one); offline there is nothing to ask.
      if (navigator.onLine) void registration.update().catch(() => undefined);
    },
    (error: unknown) => {
      // Offline, a worker already in charge cannot be checked for updates: it still serves.
      if (container.controller) return;
      show(
        'failed',
        'offline use unavailable',
        `The service worker did not register: ${error instanceof Error ? error.message : String(error)}`,
      );
    },
  );
}

/** This page's own files, as precache keys: the page itself, its scripts and style sheets. */
function pageFiles(): string[] {
  const urls = [location.href];
  for (const el of document.querySelectorAll<HTMLScriptElement>('script[src]')) urls.push(el.src);
  for (const el of document.querySelectorAll<HTMLLinkElement>(
    'link[rel="stylesheet"][href], link[rel="modulepreload"][href]',
  ))
    urls.push(el.href);
  return urls.filter((u) => new URL(u).origin === location.origin).map(precacheKey);
}
