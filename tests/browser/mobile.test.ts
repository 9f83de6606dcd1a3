// The app on a phone: Chromium in device mode (390×844, touch, 3× pixels, mobile viewport). No
// horizontal scroll, the canvas first and wholly on screen, every control at least 44 px for a
// finger, and the pattern field and play controls work by tapping. No console errors.
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import {
  BEATS_TIMEOUT_MS,
  debugSnapshot,
  openApp,
  openBrowser,
  RESULTS_DIR,
  waitFrames,
  type BrowserSession,
} from './harness';

const PHONE = { width: 390, height: 844 };
/** Smallest touch target, CSS pixels (WCAG 2.5.5, Apple's and Android's guidance). */
const TARGET_PX = 44;

let b: BrowserSession;

beforeAll(async () => {
  b = await openBrowser({
    context: { viewport: PHONE, isMobile: true, hasTouch: true, deviceScaleFactor: 3 },
  });
});

afterAll(async () => {
  await b?.close();
});

describe('on a 390×844 touch screen', () => {
  it('fits the width, shows the canvas first, and every control is big enough to touch', async () => {
    const errorsBefore = b.errors.length;
    const page = await openApp(b, '?pattern=531');
    await waitFrames(page, 5);
    await page.screenshot({ path: join(RESULTS_DIR, 'mobile-531.png') });
    await page.screenshot({ path: join(RESULTS_DIR, 'mobile-531-page.png'), fullPage: true });
    const widths = await page.evaluate(() => ({
      inner: window.innerWidth,
      scroll: document.documentElement.scrollWidth,
      body: document.body.scrollWidth,
    }));
    expect(widths.inner).toBe(PHONE.width);
    expect(widths.scroll).toBeLessThanOrEqual(PHONE.width);
    expect(widths.body).toBeLessThanOrEqual(PHONE.width);

    // The canvas is the first panel, near the top, wholly on screen without scrolling.
    const canvas = (await page.locator('#view').boundingBox())!;
    expect(canvas.y).toBeLessThan(PHONE.height * 0.2);
    expect(canvas.y + canvas.height).toBeLessThanOrEqual(PHONE.height);
    expect(canvas.height).toBeGreaterThan(PHONE.height * 0.35);
    expect(canvas.width).toBeGreaterThan(PHONE.width * 0.85);
    const panelTops = await page.evaluate(() =>
      Array.from(document.querySelectorAll('main > section'), (s) => ({
        name: s.className,
        top: s.getBoundingClientRect().top,
      })),
    );
    const stage = panelTops.find((p) => p.name === 'stage')!;
    for (const p of panelTops) if (p !== stage) expect(p.top).toBeGreaterThan(stage.top);

    // Every visible control (and, for a radio or checkbox, its label) is at least 44 px each way.
    const small = await page.evaluate((min) => {
      const out: string[] = [];
      const controls = document.querySelectorAll<HTMLElement>(
        'button, select, input, textarea, a[href], summary',
      );
      for (const el of controls) {
        const style = getComputedStyle(el);
        if (el.closest('[hidden]') || style.display === 'none' || style.visibility === 'hidden')
          continue;
        // A radio's or checkbox's touch target is its label (a tap on the label toggles it).
        const input = el instanceof HTMLInputElement ? el : null;
        const target =
          input && (input.type === 'radio' || input.type === 'checkbox')
            ? (input.labels?.[0] ?? input)
            : el;
        const box = target.getBoundingClientRect();
        if (box.width === 0 && box.height === 0) continue;
        if (box.width < min || box.height < min)
          out.push(
            `${el.tagName.toLowerCase()}#${el.id || '?'} ${Math.round(box.width)}×${Math.round(box.height)}`,
          );
      }
      return out;
    }, TARGET_PX);
    expect(small).toEqual([]);
    expect(b.errors.slice(errorsBefore)).toEqual([]);
    await page.close();
  });

  it('the pattern field and the play controls work by tapping', async () => {
    const errorsBefore = b.errors.length;
    const page = await openApp(b, '?pattern=3');
    await waitFrames(page, 5);
    // Tap the field, type a pattern, Enter: the juggler switches to it.
    await page.tap('#pattern');
    await expect(page.evaluate(() => document.activeElement?.id)).resolves.toBe('pattern');
    await page.keyboard.press('Control+A');
    await page.keyboard.type('97531');
    await page.keyboard.press('Enter');
    await expect
      .poll(() => page.locator('#f-balls').textContent(), { timeout: BEATS_TIMEOUT_MS })
      .toBe('5');

    // Pause by tapping: simulated time stops while frames are still drawn.
    await page.tap('#play');
    await expect(page.locator('#play').textContent()).resolves.toBe('Play');
    await expect(page.locator('#play').getAttribute('aria-pressed')).resolves.toBe('false');
    const paused = (await debugSnapshot(page))!.timeS;
    await waitFrames(page, 10);
    expect((await debugSnapshot(page))!.timeS).toBe(paused);
    // One tap on Step: exactly one 10 ms step.
    await page.tap('#step');
    await expect.poll(async () => (await debugSnapshot(page))!.timeS).toBeCloseTo(paused + 0.01, 6);
    // Play again: time moves on.
    await page.tap('#play');
    await expect(page.locator('#play').textContent()).resolves.toBe('Pause');
    await expect
      .poll(async () => (await debugSnapshot(page))!.timeS)
      .toBeGreaterThan(paused + 0.05);
    expect(b.errors.slice(errorsBefore)).toEqual([]);
    await page.close();
  });
});
