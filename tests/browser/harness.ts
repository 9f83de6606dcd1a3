// Browser test harness: Debian's Chromium via playwright-core (flags in docs/design.md, fresh profile), a
// `vite preview` of dist/ on a free loopback port, console-error capture and screenshots.
import { mkdirSync, mkdtempSync, rmSync, existsSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { chromium, type Browser, type BrowserContext, type Page } from 'playwright-core';
import { preview, type PreviewServer } from 'vite';

export const ROOT = resolve(import.meta.dirname, '../..');
export const RESULTS_DIR = join(ROOT, 'test-results');
export const CHROMIUM = '/usr/bin/chromium';

export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--enable-unsafe-swiftshader',
  '--use-angle=swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];

export async function freePort(): Promise<number> {
  return new Promise((ok, fail) => {
    const srv = createServer();
    srv.once('error', fail);
    srv.listen(0, '127.0.0.1', () => {
      const addr = srv.address();
      const port = typeof addr === 'object' && addr ? addr.port : 0;
      srv.close(() => ok(port));
    });
  });
}

export interface BrowserSession {
  context: BrowserContext;
  baseUrl: string;
  /** Console errors and page errors seen so far, one string each. */
  errors: string[];
  close(): Promise<void>;
}

export interface BrowserOptions {
  /** Context options over the defaults (a 1280×900 desktop): a phone's viewport, touch, scale. */
  context?: Omit<NonNullable<Parameters<typeof chromium.launchPersistentContext>[1]>, 'args'>;
  /** The built site to serve (default `dist/`): a copy a test may change, as a new release. */
  distDir?: string;
}

/** Serve `dist/` with vite preview and open Chromium on a fresh profile. */
export async function openBrowser(options: BrowserOptions = {}): Promise<BrowserSession> {
  const distDir = options.distDir ?? join(ROOT, 'dist');
  if (!existsSync(join(distDir, 'index.html')))
    throw new Error(`${distDir} is missing: run \`npx vite build\` first (npm test does)`);
  if (!existsSync(CHROMIUM)) throw new Error(`${CHROMIUM} is missing: apt-get install -y chromium`);
  mkdirSync(RESULTS_DIR, { recursive: true });
  const port = await freePort();
  const server: PreviewServer = await preview({
    root: ROOT,
    logLevel: 'warn',
    build: { outDir: distDir },
    preview: { host: '127.0.0.1', port, strictPort: true, open: false },
  });
  const profile = mkdtempSync(join(tmpdir(), 'cascade-chromium-'));
  let browser: Browser | null = null;
  try {
    const context = await chromium.launchPersistentContext(profile, {
      executablePath: CHROMIUM,
      headless: true,
      args: CHROMIUM_ARGS,
      viewport: { width: 1280, height: 900 },
      // The build registers a service worker, and requests it answers from its cache never reach
      // Playwright's routes (policies.test.ts substitutes files with them): only the offline
      // test, which is about the worker, lets it run.
      serviceWorkers: 'block',
      ...options.context,
    });
    browser = context.browser();
    const errors: string[] = [];
    const watch = (page: Page): void => {
      page.on('console', (msg) => {
        if (msg.type() === 'error') errors.push(`${page.url()}: ${msg.text()}`);
      });
      page.on('pageerror', (err) => errors.push(`${page.url()}: ${err.message}`));
      // Name the failing resource (a console "Failed to load resource" message does not).
      page.on('response', (r) => {
        if (r.status() >= 400) errors.push(`${r.url()}: HTTP ${r.status()}`);
      });
    };
    context.pages().forEach(watch);
    context.on('page', watch);
    return {
      context,
      baseUrl: `http://127.0.0.1:${port}/`,
      errors,
      async close() {
        await context.close();
        await new Promise<void>((ok) => server.httpServer.close(() => ok()));
        rmSync(profile, { recursive: true, force: true });
      },
    };
  } catch (e) {
    await browser?.close();
    await new Promise<void>((ok) => server.httpServer.close(() => ok()));
    rmSync(profile, { recursive: true, force: true });
    throw e;
  }
}

/**
 * How long a test waits for the juggler to reach a state that takes simulated beats: a new pattern
 * begun (after a transition's throws or a ball fed in), the balls of a start all on stage.
 * Simulated time moves with the frames, and on a loaded machine they come slowly: one clean-clone
 * run needed 5.8 s for a ball added, another more than 20 s for a switch from `51` to `4`.
 */
export const BEATS_TIMEOUT_MS = 60_000;

/** Wait until the page's debug hook has drawn at least `n` more frames than now. */
export async function waitFrames(page: Page, n: number, timeoutMs = 30_000): Promise<void> {
  const start = await page.evaluate(
    () =>
      (globalThis as unknown as { cascadeDebug?: { frames(): number } }).cascadeDebug?.frames() ??
      0,
  );
  await page.waitForFunction(
    (target) =>
      ((globalThis as unknown as { cascadeDebug?: { frames(): number } }).cascadeDebug?.frames() ??
        0) >= target,
    start + n,
    { timeout: timeoutMs },
  );
}

export interface DebugSnapshot {
  timeS: number;
  ballCount: number;
  balls: number[];
}

export async function debugSnapshot(page: Page): Promise<DebugSnapshot | null> {
  return page.evaluate(
    () =>
      (
        globalThis as unknown as { cascadeDebug?: { snapshot(): DebugSnapshot | null } }
      ).cascadeDebug?.snapshot() ?? null,
  );
}

/**
 * Wait until the page has finished loading (or failing to load) the learned policies: from then on
 * no policy arrival restarts the juggler, so simulated time only moves forward.
 */
/** A new page on the app at `query`, once its debug hooks exist and its policies have settled. */
export async function openApp(b: BrowserSession, query: string): Promise<Page> {
  const page = await b.context.newPage();
  await page.goto(`${b.baseUrl}${query}`);
  await page.waitForFunction(() => 'cascadeDebug' in globalThis, null, { timeout: 30_000 });
  await waitPoliciesSettled(page);
  return page;
}

export async function waitPoliciesSettled(page: Page, timeoutMs = 60_000): Promise<void> {
  await page.waitForSelector('#controller-badge[data-loading="false"]', {
    state: 'attached',
    timeout: timeoutMs,
  });
}
