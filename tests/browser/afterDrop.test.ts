// The page after a drop (issue 34): 9 with the learned policies and the human noise drops within
// seconds; 3 typed and entered then is juggled (no refusal), and Restart starts the field's pattern.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openApp, openBrowser, waitFrames, type BrowserSession } from './harness';

let b: BrowserSession;

beforeAll(async () => {
  b = await openBrowser();
});

afterAll(async () => {
  await b?.close();
});

interface Hooks {
  stats(): { drops: number; simSeconds: number } | null;
  settings(): { pattern: string };
}

const hooks = (page: Page, what: 'drops' | 'pattern' | 'time') =>
  page.evaluate((w) => {
    const h = (globalThis as unknown as { cascadeDebug: Hooks }).cascadeDebug;
    if (w === 'pattern') return h.settings().pattern;
    const s = h.stats();
    return w === 'drops' ? (s?.drops ?? 0) : (s?.simSeconds ?? 0);
  }, what);

describe('the page after a drop', () => {
  it('/?pattern=9: after its first drop, 3 entered is juggled and Restart starts the field', async () => {
    const page = await openApp(b, '?pattern=9');
    await page.waitForFunction(
      () =>
        ((globalThis as unknown as { cascadeDebug: Hooks }).cascadeDebug.stats()?.drops ?? 0) > 0,
      null,
      { timeout: 60_000 },
    );
    await page.locator('#pattern').fill('3');
    await page.locator('#pattern').press('Enter');
    await waitFrames(page, 5);
    const notices = await page.locator('#notices .notice').allTextContents();
    expect(notices.filter((n) => /Cannot switch/.test(n))).toEqual([]);
    expect(await hooks(page, 'pattern')).toBe('3');
    expect(new URL(page.url()).searchParams.get('pattern')).toBe('3');
    // Said in words where the page shows pattern changes.
    await page.waitForFunction(
      () =>
        /so the juggler picks (it|them) up and starts 3 afresh/.test(
          document.getElementById('f-change')?.textContent ?? '',
        ),
      null,
      { timeout: 10_000 },
    );
    // Restart starts what the field shows, not the pattern juggled.
    await page.locator('#pattern').fill('5');
    await page.locator('#restart').click();
    await waitFrames(page, 5);
    expect(await hooks(page, 'pattern')).toBe('5');
    expect(await hooks(page, 'time')).toBeLessThan(2);
    await page.close();
  }, 120_000);
});
