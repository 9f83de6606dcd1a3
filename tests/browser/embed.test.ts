// The embed page, its iframe snippet in a plain page, and the <cascade-juggler> element built by
// `npm run build:lib`, each rendering the juggler in Chromium: `policies=` alone, a catch policy
// answering NaN, and many restarts of one element (each a new WebGL context).
import { execFileSync } from 'node:child_process';
import {
  createReadStream,
  existsSync,
  mkdirSync,
  mkdtempSync,
  rmSync,
  writeFileSync,
} from 'node:fs';
import { createServer, type Server } from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join, normalize } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ACTION_SIZE } from '../../src/env/actions';
import { CATCH_OBS_SIZE, THROW_OBS_SIZE } from '../../src/env/observations';
import { fixtureMetadata, linearTanhModel, nanModel } from './onnxFixture';
import {
  BEATS_TIMEOUT_MS,
  debugSnapshot,
  freePort,
  openBrowser,
  RESULTS_DIR,
  ROOT,
  waitFrames,
  waitPoliciesSettled,
  type BrowserSession,
} from './harness';
import { decodePng, pixelSummary } from './png';

let b: BrowserSession;
let libDir = '';
let docsServer: Server | null = null;
let docsUrl = '';

const TYPES: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.mjs': 'text/javascript',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
  '.css': 'text/css',
};

beforeAll(async () => {
  b = await openBrowser();
  // Build the library into a temporary folder (the same config as `npm run build:lib`).
  libDir = mkdtempSync(join(tmpdir(), 'cascade-lib-'));
  execFileSync(
    join(ROOT, 'node_modules/.bin/vite'),
    [
      'build',
      '--config',
      'vite.lib.config.ts',
      '--outDir',
      join(libDir, 'dist-lib'),
      '--logLevel',
      'warn',
    ],
    { cwd: ROOT, stdio: 'inherit' },
  );
  // A policies folder as a docs site would copy it; the models are test fixtures (random linear
  // actors with the right sizes), enough to run the learned path through dist-lib/ort/.
  mkdirSync(join(libDir, 'policies'));
  for (const [role, obsSize, seed] of [
    ['catch', CATCH_OBS_SIZE, 1],
    ['throw', THROW_OBS_SIZE, 2],
  ] as const) {
    writeFileSync(
      join(libDir, 'policies', `${role}.onnx`),
      linearTanhModel(obsSize, ACTION_SIZE, seed),
    );
    writeFileSync(join(libDir, 'policies', `${role}.json`), JSON.stringify(fixtureMetadata(role)));
  }
  // The same folder with a catch model that loads but answers NaN to every observation.
  mkdirSync(join(libDir, 'policies-nan'));
  for (const role of ['catch', 'throw'] as const)
    writeFileSync(
      join(libDir, 'policies-nan', `${role}.json`),
      JSON.stringify(fixtureMetadata(role)),
    );
  writeFileSync(join(libDir, 'policies-nan', 'catch.onnx'), nanModel(CATCH_OBS_SIZE, ACTION_SIZE));
  writeFileSync(
    join(libDir, 'policies-nan', 'throw.onnx'),
    linearTanhModel(THROW_OBS_SIZE, ACTION_SIZE, 2),
  );
  // Pages with one or two elements each, for the tests below.
  const elementPage = (name: string, elements: string): void =>
    writeFileSync(
      join(libDir, name),
      `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>${name}</title></head><body>
<script type="module" src="./dist-lib/cascade-juggler.js"></script>
${elements}
</body></html>`,
    );
  const small = 'style="width:240px;height:180px"';
  elementPage(
    'policies-alone.html',
    `<cascade-juggler pattern="3" view="2d" policies="./policies/" ${small}></cascade-juggler>`,
  );
  elementPage(
    'nan-catch.html',
    `<cascade-juggler pattern="3" view="2d" controller="learned" policies="./policies-nan/" ${small}></cascade-juggler>`,
  );
  elementPage(
    'noise.html',
    `<cascade-juggler pattern="3" view="2d" noise="12" seed="5" ${small}></cascade-juggler>`,
  );
  elementPage(
    'restarts.html',
    `<cascade-juggler pattern="3" view="2d" ${small}></cascade-juggler>
<cascade-juggler pattern="3" view="2d" ${small}></cascade-juggler>`,
  );
  // A docs page of 24 demos, all in view at once: more than Chromium's 16 WebGL contexts.
  elementPage(
    'many.html',
    Array.from(
      { length: 24 },
      (_, i) =>
        `<cascade-juggler pattern="${['3', '441', '531'][i % 3]}" view="${i % 2 ? '3d' : '2d'}" style="width:150px;height:110px"></cascade-juggler>`,
    ).join('\n'),
  );
  // A policies folder that is not there: the element says why it juggles on the reference.
  elementPage(
    'missing-policies.html',
    `<cascade-juggler pattern="3" view="2d" policies="./no-such-policies/" ${small}></cascade-juggler>`,
  );
  // A plain HTML page as on a docs site: the README's snippet, nothing else.
  writeFileSync(
    join(libDir, 'index.html'),
    `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>docs</title></head><body>
<h1>A docs page</h1>
<script type="module" src="./dist-lib/cascade-juggler.js"></script>
<cascade-juggler pattern="531" view="2d" style="width:480px;height:360px"></cascade-juggler>
<cascade-juggler pattern="532" view="2d" style="width:240px;height:180px"></cascade-juggler>
<cascade-juggler pattern="3" view="3d" controller="learned" policies="./policies/" style="width:240px;height:180px"></cascade-juggler>
</body></html>`,
  );
  const port = await freePort();
  docsServer = createServer((req, res) => {
    const path = normalize(decodeURIComponent((req.url ?? '/').split('?')[0])).replace(
      /^(\.\.[/\\])+/,
      '',
    );
    const file = join(libDir, path === '/' ? 'index.html' : path);
    if (!file.startsWith(libDir) || !existsSync(file)) {
      res.statusCode = 404;
      res.end('not found');
      return;
    }
    res.setHeader('Content-Type', TYPES[extname(file)] ?? 'application/octet-stream');
    createReadStream(file).pipe(res);
  });
  await new Promise<void>((ok) => docsServer!.listen(port, '127.0.0.1', () => ok()));
  docsUrl = `http://127.0.0.1:${port}/`;
});

afterAll(async () => {
  await b?.close();
  await new Promise<void>((ok) => (docsServer ? docsServer.close(() => ok()) : ok()));
  if (libDir) rmSync(libDir, { recursive: true, force: true });
});

describe('embedding', () => {
  it('embed.html?pattern=531 renders with minimal chrome', async () => {
    const page = await b.context.newPage();
    await page.setViewportSize({ width: 480, height: 360 });
    await page.goto(`${b.baseUrl}embed.html?pattern=531&view=2d`);
    await page.waitForFunction(() => 'cascadeDebug' in globalThis);
    await waitPoliciesSettled(page);
    await waitFrames(page, 5);
    const a = await debugSnapshot(page);
    await waitFrames(page, 20);
    const c = await debugSnapshot(page);
    expect(c!.timeS).toBeGreaterThan(a!.timeS);
    expect(a!.balls.some((v, i) => Math.abs(v - c!.balls[i]) > 1e-3)).toBe(true);
    await expect(page.locator('#embed-pattern').textContent()).resolves.toBe('531');
    const png = await page.screenshot({ path: join(RESULTS_DIR, 'embed-531.png') });
    expect(pixelSummary(decodePng(png)).nonBackgroundFraction).toBeGreaterThan(0.02);
    // The canvas fills the frame (sized by the iframe), less the thin bar.
    const box = (await page.locator('#view').boundingBox())!;
    expect(box.width).toBe(480);
    expect(box.height).toBeGreaterThan(360 * 0.75);
    await page.close();
  });

  it('embed.html?pattern=%5B54%5D (multiplex) juggles the default with one notice', async () => {
    const page = await b.context.newPage();
    await page.goto(`${b.baseUrl}embed.html?pattern=%5B54%5D&view=2d`);
    await page.waitForFunction(() => 'cascadeDebug' in globalThis);
    // The balls after the first are fed in over the first beats: wait for all 3 on stage.
    await expect
      .poll(async () => (await debugSnapshot(page))?.ballCount, { timeout: BEATS_TIMEOUT_MS })
      .toBe(3);
    const a = await debugSnapshot(page);
    await waitFrames(page, 20);
    const c = await debugSnapshot(page);
    expect(c!.timeS).toBeGreaterThan(a!.timeS);
    await expect(page.locator('#embed-pattern').textContent()).resolves.toBe('3');
    const notices = await page.locator('#notices').textContent();
    expect(notices?.match(/showing 3 instead/g)).toHaveLength(1);
    await page.close();
  });

  it('the iframe snippet from the app works in a plain page', async () => {
    const app = await b.context.newPage();
    await app.goto(`${b.baseUrl}?pattern=441`);
    const snippet = await app.locator('#embed-snippet').inputValue();
    await app.close();
    expect(snippet).toMatch(/^<iframe src="[^"]+embed\.html\?pattern=441[^"]*"/);
    const page = await b.context.newPage();
    await page.setContent(`<!doctype html><html><body><h1>My page</h1>${snippet}</body></html>`);
    const frame = page.frameLocator('iframe');
    await expect
      .poll(() => frame.locator('#embed-pattern').textContent(), { timeout: 30_000 })
      .toBe('441');
    const handle = await page.locator('iframe').elementHandle();
    const inner = await handle!.contentFrame();
    await inner!.waitForFunction(
      () =>
        ((
          globalThis as unknown as { cascadeDebug?: { frames(): number } }
        ).cascadeDebug?.frames() ?? 0) > 10,
    );
    const png = await page
      .locator('iframe')
      .screenshot({ path: join(RESULTS_DIR, 'embed-iframe-441.png') });
    expect(pixelSummary(decodePng(png)).nonBackgroundFraction).toBeGreaterThan(0.02);
    await page.close();
  });

  it('<cascade-juggler> from the library build renders in a plain HTML page', async () => {
    const page = await b.context.newPage();
    const errorsBefore = b.errors.length;
    await page.goto(docsUrl);
    const el = page.locator('cascade-juggler').first();
    await page.waitForFunction(() => {
      const e = document.querySelector('cascade-juggler') as unknown as { frames?: number } | null;
      return (e?.frames ?? 0) > 10;
    });
    const png = await el.screenshot({ path: join(RESULTS_DIR, 'custom-element-531.png') });
    const pixels = pixelSummary(decodePng(png));
    expect(pixels.nonBackgroundFraction).toBeGreaterThan(0.02);
    expect(pixels.distinctColours).toBeGreaterThan(20);
    // The second element's pattern is not valid: it says so and juggles the default instead.
    const notice = await page.evaluate(
      () =>
        document.querySelectorAll('cascade-juggler')[1]?.shadowRoot?.querySelector('.notice')
          ?.textContent ?? '',
    );
    expect(notice).toContain('532');
    // The third runs the learned path: policies fetched, wasm loaded from dist-lib/ort/.
    await expect
      .poll(
        () =>
          page.evaluate(
            () =>
              document.querySelectorAll('cascade-juggler')[2]?.shadowRoot?.querySelector('.badge')
                ?.textContent ?? '',
          ),
        { timeout: 30_000 },
      )
      .toBe('learned');
    await page.screenshot({ path: join(RESULTS_DIR, 'custom-element-docs-page.png') });
    expect(b.errors.slice(errorsBefore)).toEqual([]);
    await page.close();
  });

  it('<cascade-juggler policies=...> alone runs the learned controller', async () => {
    const page = await b.context.newPage();
    await page.goto(`${docsUrl}policies-alone.html`);
    await expect.poll(() => shadowText(page, 0, '.badge'), { timeout: 30_000 }).toBe('learned');
    await page.close();
  });

  it('the embed page and <cascade-juggler> show the compact noise margin', async () => {
    const page = await b.context.newPage();
    await page.goto(`${b.baseUrl}embed.html?pattern=3&view=2d`);
    await expect
      .poll(() => page.locator('#embed-margin').textContent(), { timeout: 90_000 })
      .toMatch(/^margin (≥ |< )?\d+\.\d+×$|^margin drops$/);
    expect(await page.locator('#embed-margin').getAttribute('title')).toMatch(/human/);
    await page.close();
    const docs = await b.context.newPage();
    await docs.goto(`${docsUrl}policies-alone.html`);
    await expect
      .poll(() => shadowText(docs, 0, '.margin'), { timeout: 90_000 })
      .toMatch(/^noise margin (≥ |< )?\d+\.\d+×$|^noise margin drops$/);
    await docs.close();
  });

  it("embed.html and <cascade-juggler> take noise and seed, checked like the app's URL", async () => {
    const page = await b.context.newPage();
    await page.goto(`${b.baseUrl}embed.html?pattern=3&noise=0&seed=7`);
    await waitFrames(page, 5);
    const full = new URL((await page.locator('#open-full').getAttribute('href'))!);
    expect([full.searchParams.get('noise'), full.searchParams.get('seed')]).toEqual(['0', '7']);
    expect(await page.locator('#notices').textContent()).toBe('');
    await page.goto(`${b.baseUrl}embed.html?pattern=3&noise=lots`);
    await expect(page.locator('#notices').textContent()).resolves.toBe(
      'noise=“lots” is not a number; using the default.',
    );
    await page.close();

    const docs = await b.context.newPage();
    await docs.goto(`${docsUrl}noise.html`);
    await waitElementFrames(docs, 0, 5);
    const settings = () =>
      docs.evaluate(() => {
        const el = document.querySelector('cascade-juggler') as unknown as {
          settings(): { settings: { noiseScale: number; seed: number } };
        };
        return el.settings().settings;
      });
    // noise="12" is refused with one sentence: the human default, and the seed as given.
    expect(await shadowText(docs, 0, '.notice')).toBe(
      'noise=“12” is outside 0–3× the human noise; using the default.',
    );
    expect(await settings()).toMatchObject({ noiseScale: 1, seed: 5 });
    // A new noise restarts the element (its frame count starts again) without the notice.
    await waitElementFrames(docs, 0, 30);
    const [before, after] = await docs.evaluate(async () => {
      const el = document.querySelector('cascade-juggler') as unknown as HTMLElement & {
        frames: number;
      };
      const was = el.frames;
      el.setAttribute('noise', '0');
      await new Promise((ok) => setTimeout(ok, 50));
      return [was, el.frames];
    });
    expect(after).toBeLessThan(before);
    await expect.poll(() => shadowText(docs, 0, '.notice')).toBe('');
    expect(await settings()).toMatchObject({ noiseScale: 0, seed: 5 });
    await waitElementFrames(docs, 0, 5);
    await docs.close();
  });

  it('<cascade-juggler> with a catch policy answering NaN: reference catch, and says why', async () => {
    const page = await b.context.newPage();
    const errorsBefore = b.errors.length;
    await page.goto(`${docsUrl}nan-catch.html`);
    await expect
      .poll(() => shadowText(page, 0, '.badge'), { timeout: 30_000 })
      .toBe('learned (reference catch)');
    expect(await shadowText(page, 0, '.notice')).toMatch(
      /^The catch policy stopped working at \d+\.\d\d s \(learned:catch: the model produced NaN for action \d+\); the reference controller catches from now on\.$/,
    );
    // It goes on juggling on the reference catch.
    await waitElementFrames(page, 0, 10);
    expect(b.errors.slice(errorsBefore)).toEqual([]);
    await page.close();
  });

  it('restarting one element 20 times leaves the other drawing (WebGL contexts released)', async () => {
    const page = await b.context.newPage();
    const warnings: string[] = [];
    page.on('console', (m) => {
      if (m.text().includes('Too many active WebGL contexts')) warnings.push(m.text());
    });
    const errorsBefore = b.errors.length;
    await page.goto(`${docsUrl}restarts.html`);
    await waitElementFrames(page, 0, 5);
    await waitElementFrames(page, 1, 5);
    // Chromium keeps at most 16 live WebGL contexts and drops the oldest (the first element's)
    // beyond that; each restart makes a fresh canvas and context.
    await page.evaluate(async () => {
      const el = document.querySelectorAll('cascade-juggler')[1];
      for (let k = 0; k < 20; k++) {
        el.setAttribute('pattern', k % 2 === 0 ? '441' : '3');
        await new Promise((ok) => requestAnimationFrame(ok));
        await new Promise((ok) => requestAnimationFrame(ok));
      }
    });
    await waitElementFrames(page, 0, 10);
    await waitElementFrames(page, 1, 5);
    const lost = await page.evaluate(() =>
      [...document.querySelectorAll('cascade-juggler')].map(
        (e) => e.shadowRoot?.querySelector('canvas')?.getContext('webgl2')?.isContextLost() ?? null,
      ),
    );
    expect(lost).toEqual([false, false]);
    const png = await page.locator('cascade-juggler').first().screenshot();
    expect(pixelSummary(decodePng(png)).nonBackgroundFraction).toBeGreaterThan(0.02);
    expect(warnings).toEqual([]);
    expect(b.errors.slice(errorsBefore)).toEqual([]);
    await page.close();
  });
});

describe('<cascade-juggler> on a crowded or broken docs page', () => {
  it('24 elements on one page all draw; those past the WebGL budget draw flat and say so', async () => {
    const page = await b.context.newPage();
    try {
      const warnings: string[] = [];
      page.on('console', (m) => {
        if (m.text().includes('Too many active WebGL contexts')) warnings.push(m.text());
      });
      await page.goto(`${docsUrl}many.html`);
      // 24 jugglers on one thread of a loaded machine: frames come slowly, so wait longer.
      for (let i = 0; i < 24; i++) await waitElementFrames(page, i, 3, 90_000);
      const states = await page.evaluate(() =>
        [...document.querySelectorAll('cascade-juggler')].map((e) => {
          const el = e as unknown as { renderer: string | null };
          const canvas = e.shadowRoot?.querySelector('canvas');
          return {
            renderer: el.renderer,
            lost: el.renderer === 'webgl' ? canvas?.getContext('webgl2')?.isContextLost() : false,
            notice: e.shadowRoot?.querySelector('.notice')?.textContent ?? '',
          };
        }),
      );
      expect(states.filter((s) => s.renderer === 'webgl').length).toBeGreaterThanOrEqual(8);
      expect(states.filter((s) => s.renderer === 'flat').length).toBeGreaterThan(0);
      for (const s of states) {
        expect(s.lost).toBe(false);
        expect(s.notice).toBe(
          s.renderer === 'flat'
            ? '3-D view unavailable: too many WebGL contexts on this page; showing the flat front view.'
            : '',
        );
      }
      // Every one of them shows a juggler (none left blank by a context the browser took).
      await page.screenshot({ path: join(RESULTS_DIR, 'custom-element-24.png') });
      const els = page.locator('cascade-juggler');
      for (let i = 0; i < 24; i++) {
        const png = await els.nth(i).screenshot({ timeout: 60_000 });
        expect(pixelSummary(decodePng(png)).nonBackgroundFraction, `element ${i}`).toBeGreaterThan(
          0.02,
        );
      }
      expect(warnings).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('policies that fail to load: the notice gives the reason, not only the tooltip', async () => {
    const page = await b.context.newPage();
    await page.goto(`${docsUrl}missing-policies.html`);
    await page.waitForFunction(
      () =>
        document
          .querySelector('cascade-juggler')
          ?.shadowRoot?.querySelector('.badge')
          ?.getAttribute('data-loading') === 'false',
      null,
      { timeout: 30_000 },
    );
    expect(await shadowText(page, 0, '.badge')).toBe('reference');
    const notice = await shadowText(page, 0, '.notice');
    expect(notice).toMatch(/^Learned policies not loaded: .*no-such-policies\/.+/);
    expect(notice).toMatch(/The reference controller juggles instead\.$/);
    await page.close();
  });
});

/** The text of `selector` in the shadow root of the page's `index`-th <cascade-juggler>. */
async function shadowText(page: Page, index: number, selector: string): Promise<string> {
  return page.evaluate(
    ([i, sel]) =>
      document.querySelectorAll('cascade-juggler')[i]?.shadowRoot?.querySelector(sel)
        ?.textContent ?? '',
    [index, selector] as const,
  );
}

/** Wait until the page's `index`-th <cascade-juggler> has drawn `n` more frames than now. */
async function waitElementFrames(
  page: Page,
  index: number,
  n: number,
  timeoutMs = 30_000,
): Promise<void> {
  const frames = (i: number): number =>
    (document.querySelectorAll('cascade-juggler')[i] as unknown as { frames?: number } | undefined)
      ?.frames ?? 0;
  const start = await page.evaluate(frames, index);
  await page.waitForFunction(
    ([i, target]) =>
      ((document.querySelectorAll('cascade-juggler')[i] as unknown as { frames?: number })
        ?.frames ?? 0) >= target,
    [index, start + n] as const,
    { timeout: timeoutMs },
  );
}
