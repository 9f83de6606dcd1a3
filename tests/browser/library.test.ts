// The pattern library panel in Chromium: a labelled search field reached by keyboard, matches as
// links that juggle the pattern when followed, the passing notice instead of a failure, the
// Content-Security-Policy unchanged, and no console errors.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { PATTERN_LIBRARY } from '../../src/ui/library/patternLibrary';
import {
  BEATS_TIMEOUT_MS,
  debugSnapshot,
  openApp,
  openBrowser,
  type BrowserSession,
} from './harness';

let b: BrowserSession;

beforeAll(async () => {
  b = await openBrowser();
});

afterAll(async () => {
  await b?.close();
});

const open = (query: string): Promise<Page> => openApp(b, query);

const pattern = (page: Page) => new URL(page.url()).searchParams.get('pattern');

describe('pattern library panel', () => {
  it('is searched from the keyboard and its link juggles the pattern', async () => {
    const page = await open('?pattern=3');
    const total = PATTERN_LIBRARY.length;
    await expect
      .poll(() => page.locator('#library-count').textContent())
      .toBe(`${total} of ${total} patterns match; the first 40 are listed.`);
    // Tab from the examples menu reaches the search field next.
    await page.locator('#examples').focus();
    await page.keyboard.press('Tab');
    expect(await page.evaluate(() => document.activeElement?.id)).toBe('library-search');
    await page.keyboard.type('4-ball shower');
    await expect
      .poll(() => page.locator('#library-count').textContent())
      .toBe(`4 of ${total} patterns match.`);
    const link = page.locator('#library-results a');
    expect(await link.allTextContents()).toEqual([
      '4-ball shower',
      '4-ball half shower',
      '4-ball sync shower',
      '4-ball sync shower, switching sides',
    ]);
    expect(await link.first().getAttribute('href')).toBe('?pattern=71');
    // The link is the next stop after the field; Enter follows it.
    await page.keyboard.press('Tab');
    expect(await page.evaluate(() => document.activeElement?.textContent)).toBe('4-ball shower');
    await page.keyboard.press('Enter');
    await page.waitForURL(/pattern=71/);
    await page.waitForFunction(() => 'cascadeDebug' in globalThis, null, { timeout: 30_000 });
    expect(await page.locator('#pattern').inputValue()).toBe('71');
    // The balls after the first two are fed in over the first beats (director/startup.ts).
    await expect
      .poll(async () => (await debugSnapshot(page))!.ballCount, { timeout: BEATS_TIMEOUT_MS })
      .toBe(4);
    await page.close();
  });

  it('finds notation and says a passing pattern is not juggled here; its link falls back', async () => {
    const page = await open('?pattern=3');
    await page.getByLabel('Pattern library: search by name or notation').fill('<3p|3p><3|3>');
    const first = page.locator('#library-results li').first();
    await expect.poll(() => first.locator('a').textContent()).toBe('6-club 2-count');
    expect(await first.textContent()).toContain('Not juggled here (passing:');
    await page.getByLabel('Pattern library: search by name or notation').fill('zzzz');
    await expect
      .poll(() => page.locator('#library-count').textContent())
      .toBe(`No pattern of the ${PATTERN_LIBRARY.length} matches.`);
    expect(await page.locator('#library-results li').count()).toBe(0);

    // Followed, the passing link keeps its text, shows the parser's message and juggles 3.
    await page.goto(`${b.baseUrl}?pattern=%3C3p%7C3p%3E`);
    await page.waitForFunction(() => 'cascadeDebug' in globalThis, null, { timeout: 30_000 });
    expect(await page.locator('#pattern').inputValue()).toBe('<3p|3p>');
    await expect.poll(() => page.locator('#pattern-issues').textContent()).toContain('passing');
    // Two balls start in the hands; the third is fed in a moment later (director/startup.ts), so
    // the count is polled (after five frames a clean-clone CI run once saw only the two).
    await expect
      .poll(async () => (await debugSnapshot(page))!.ballCount, { timeout: BEATS_TIMEOUT_MS })
      .toBe(3);
    await expect.poll(() => pattern(page)).toBe('3');
    await page.close();
  });

  it('keeps the Content-Security-Policy and adds no inline script', async () => {
    const page = await open('?pattern=3');
    const csp = await page
      .locator('meta[http-equiv="Content-Security-Policy"]')
      .getAttribute('content');
    expect(csp).toContain("script-src 'self' 'wasm-unsafe-eval'");
    expect(csp).toContain("object-src 'none'");
    const inline = await page.evaluate(
      () => [...document.querySelectorAll('script')].filter((s) => !s.src).length,
    );
    expect(inline).toBe(0);
    await page.close();
  });

  it('logged no console errors', () => {
    expect(b.errors).toEqual([]);
  });
});
