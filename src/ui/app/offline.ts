// Offline use: in the built app, registers the service worker that vite-plugin-pwa generates
// (vite.config.ts), which precaches the pages, scripts, onnxruntime's wasm and the policies, and
// says in #offline-status when the app works offline. Each load asks for a new version, whose
// worker takes over at once (autoUpdate) and the page reloads onto it. The dev server (`npm start`)
// registers nothing.
/// <reference types="vite/client" />
/// <reference types="vite-plugin-pwa/vanillajs" />
import { byId } from '../widgets/dom';

const READY_TEXT = 'works offline';

export function registerOffline(): void {
  if (!import.meta.env.PROD || !('serviceWorker' in navigator)) return;
  const status = byId('offline-status');
  const ready = (): void => {
    status.textContent = READY_TEXT;
    status.dataset.offline = 'ready';
  };
  // Already controlled: this page came from the precache (or could have), so it works offline.
  if (navigator.serviceWorker.controller) ready();
  // A new version's worker taking over a page an older one served: reload onto it. (The plugin's
  // own reload misses an update that the check below finds before it listens.) A first install
  // also takes over (clientsClaim), but that page is already the current version.
  const hadController = navigator.serviceWorker.controller !== null;
  let reloading = false;
  navigator.serviceWorker.addEventListener('controllerchange', () => {
    if (!hadController || reloading) return;
    reloading = true;
    window.location.reload();
  });
  void import('virtual:pwa-register').then(({ registerSW }) =>
    registerSW({
      immediate: true,
      onOfflineReady: ready,
      // Ask for a new version on every load (the browser's own check may wait after a recent
      // one); offline there is nothing to ask.
      onRegisteredSW: (_url: string, registration: ServiceWorkerRegistration | undefined) => {
        if (registration && navigator.onLine) void registration.update().catch(() => undefined);
      },
      onRegisterError: (error: unknown) => {
        // Offline, a worker already in charge cannot be checked for updates: it still serves.
        if (navigator.serviceWorker.controller) return;
        status.textContent = 'offline use unavailable';
        status.title = `The service worker did not register: ${
          error instanceof Error ? error.message : String(error)
        }`;
        status.dataset.offline = 'failed';
      },
    }),
  );
}
