// The feasibility panel's difficulty check in Chromium: the margin in words and the tempo map's
// heat map come from Web Workers while the animation keeps running, with a progress bar; a new
// pattern cancels the run under way; a worker that crashes is reported in the panel and the
// juggler goes on. The report's wall clock is printed (a figure, not asserted).
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { debugSnapshot, openApp, openBrowser, type BrowserSession } from './harness';

let b: BrowserSession;

beforeAll(async () => {
  b = await openBrowser();
});

afterAll(async () => {
  await b?.close();
});

const state = (page: Page) => page.locator('#f-assess').getAttribute('data-state');
const report = (page: Page) =>
  page.evaluate(() =>
    (
      globalThis as unknown as {
        cascadeDebug: { difficulty(): { pattern: string; wallSeconds: number } | null };
      }
    ).cascadeDebug.difficulty(),
  );
const simTime = async (page: Page) => (await debugSnapshot(page))?.timeS ?? 0;

describe('difficulty check', () => {
  it('shows the margin and a heat map, with progress, while the juggler keeps going', async () => {
    const page = await openApp(b, '?pattern=5');
    await expect.poll(() => state(page), { timeout: 20_000 }).toBe('running');
    const t0 = await simTime(page);
    const seen = new Set<number>();
    await expect
      .poll(
        async () => {
          seen.add(
            Number(
              await page.locator('#f-assess-bar').evaluate((e) => (e as HTMLProgressElement).value),
            ),
          );
          return state(page);
        },
        { timeout: 120_000, interval: 200 },
      )
      .toBe('done');
    // The bar moved through values between its ends, and the animation ran meanwhile.
    expect([...seen].some((v) => v > 0 && v < 1)).toBe(true);
    expect(await simTime(page)).toBeGreaterThan(t0 + 0.5);
    expect(await page.locator('#f-margin').textContent()).toMatch(
      /^5 (sustains|drops) .*human noise/,
    );
    const cells = await page
      .locator('#f-tempo-map td')
      .evaluateAll((n) => n.map((e) => (e as HTMLElement).dataset.status));
    expect(cells).toHaveLength(24);
    for (const c of cells)
      expect(['sustains-human', 'sustains', 'drops', 'beyond-reach']).toContain(c);
    expect(await page.locator('#f-tempo-map td[data-current="true"]').count()).toBe(1);
    const r = await report(page);
    console.log(`difficulty report of 5 in Chromium: ${r?.wallSeconds.toFixed(2)} s wall`);
    await page.close();
  });

  it('cancels the run under way when the pattern changes', async () => {
    const page = await openApp(b, '?pattern=5');
    await expect.poll(() => state(page), { timeout: 20_000 }).toBe('running');
    await page.locator('#pattern').fill('3');
    await page.locator('#pattern').press('Enter');
    await expect.poll(() => state(page), { timeout: 120_000, interval: 200 }).toBe('done');
    expect((await report(page))?.pattern).toBe('3');
    expect(await page.locator('#f-margin').textContent()).toMatch(/^3 /);
    await page.close();
  });

  it('reports a crashed worker in the panel; the juggler goes on', async () => {
    const page = await b.context.newPage();
    await page.route(/feasibilityWorker[^/]*\.js/, (route) =>
      route.fulfill({ contentType: 'text/javascript', body: 'throw new Error("broken worker")' }),
    );
    await page.goto(`${b.baseUrl}?pattern=3`);
    await expect.poll(() => state(page), { timeout: 60_000 }).toBe('failed');
    expect(await page.locator('#f-margin').textContent()).toMatch(/difficulty check failed/);
    const t0 = await simTime(page);
    await expect.poll(() => simTime(page), { timeout: 20_000 }).toBeGreaterThan(t0 + 0.5);
    await page.close();
  });
});
