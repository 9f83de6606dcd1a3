// The app in Chromium from `vite build` output: it animates, shows notation errors at their span,
// round-trips its URL, escapes hostile parameters, is keyboard-usable, and logs no console errors.
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { parseSiteswap } from '../../src/siteswap';
import {
  BEATS_TIMEOUT_MS,
  debugSnapshot,
  openApp,
  openBrowser,
  RESULTS_DIR,
  waitFrames,
  waitPoliciesSettled,
  type BrowserSession,
} from './harness';
import { decodePng, pixelSummary } from './png';

let b: BrowserSession;

beforeAll(async () => {
  b = await openBrowser();
});

afterAll(async () => {
  await b?.close();
});

const open = (query: string): Promise<Page> => openApp(b, query);

async function canvasPixels(page: Page, selector: string, name: string) {
  const png = await page.locator(selector).screenshot();
  writeFileSync(join(RESULTS_DIR, name), png);
  return pixelSummary(decodePng(png));
}

describe('the app', () => {
  it('/?pattern=531 animates: balls move between frames and the canvas is drawn', async () => {
    const errorsBefore = b.errors.length;
    const page = await open('?pattern=531');
    await waitFrames(page, 5);
    const a = await debugSnapshot(page);
    await waitFrames(page, 20);
    const c = await debugSnapshot(page);
    expect(a).not.toBeNull();
    expect(c).not.toBeNull();
    expect(a!.ballCount).toBe(3);
    expect(c!.timeS).toBeGreaterThan(a!.timeS);
    const moved = a!.balls.some((v, i) => Math.abs(v - c!.balls[i]) > 1e-3);
    expect(moved).toBe(true);

    const pixels = await canvasPixels(page, '#view', 'app-531-2d.png');
    // A blank canvas is one colour; the juggler, floor grid and balls give many.
    expect(pixels.nonBackgroundFraction).toBeGreaterThan(0.02);
    expect(pixels.distinctColours).toBeGreaterThan(20);
    await page.screenshot({ path: join(RESULTS_DIR, 'app-531-page.png'), fullPage: true });

    await expect(page.locator('#f-valid').textContent()).resolves.toBe('valid');
    await expect(page.locator('#f-balls').textContent()).resolves.toBe('3');
    expect(await page.locator('#ladder path.ladder-throw').count()).toBeGreaterThan(0);
    expect(b.errors.slice(errorsBefore)).toEqual([]);
    await page.close();
  });

  it.each(['0', '%5B54%5D'])(
    '/?pattern=%s (valid, not juggleable) recovers: one notice, the default juggles, Enter works',
    async (query) => {
      const page = await open(`?pattern=${query}`);
      await waitFrames(page, 5);
      const a = await debugSnapshot(page);
      await waitFrames(page, 20);
      const c = await debugSnapshot(page);
      expect(a!.ballCount).toBe(3);
      expect(c!.timeS).toBeGreaterThan(a!.timeS);
      const notices = await page.locator('#notices .notice').allTextContents();
      expect(notices.filter((n) => /juggling 3 instead/.test(n))).toHaveLength(1);
      await page.locator('#pattern').fill('531');
      await page.locator('#pattern').press('Enter');
      await page.waitForFunction(
        () =>
          (
            globalThis as unknown as { cascadeDebug: { settings(): { pattern: string } } }
          ).cascadeDebug.settings().pattern === '531',
        null,
        { timeout: 20_000 },
      );
      await page.close();
    },
  );

  it('an invalid pattern shows the library message, underlined at its span', async () => {
    const page = await open('?pattern=3');
    const input = page.getByLabel('Siteswap');
    const text = '53#1';
    await input.fill(text);
    const expected = parseSiteswap(text);
    expect(expected.ok).toBe(false);
    if (expected.ok) return;
    const issue = expected.issues[0];
    const item = page.locator('.pattern-issue').first();
    await expect(item.textContent()).resolves.toContain(issue.message);
    await expect(item.getAttribute('data-start')).resolves.toBe(String(issue.start));
    await expect(item.getAttribute('data-end')).resolves.toBe(String(issue.end));
    await expect(input.getAttribute('aria-invalid')).resolves.toBe('true');
    // The underline covers exactly the issue's characters and sits over them in the input.
    const mark = page.locator('.pattern-overlay mark.issue-span').first();
    await expect(mark.textContent()).resolves.toBe(text.slice(issue.start, issue.end));
    const before = page.locator('.pattern-overlay span').first();
    await expect(before.textContent()).resolves.toBe(text.slice(0, issue.start));
    const inputBox = (await input.boundingBox())!;
    const markBox = (await mark.boundingBox())!;
    const charWidth = (await before.boundingBox())!.width / issue.start;
    expect(markBox.x).toBeGreaterThan(inputBox.x + issue.start * charWidth - 2);
    expect(markBox.x).toBeLessThan(inputBox.x + (issue.start + 1) * charWidth + 12);
    await page
      .locator('.pattern-field')
      .screenshot({ path: join(RESULTS_DIR, 'app-invalid-pattern.png') });
    // Enter on an invalid pattern does not replace the juggler.
    await input.press('Enter');
    await expect(page.locator('#f-balls').textContent()).resolves.toBe('3');
    // Fixing it clears the message.
    await input.fill('531');
    expect(await page.locator('.pattern-issue').count()).toBe(0);
    await page.close();
  });

  it('round-trips the documented URL and keeps it in step with the controls', async () => {
    const query = '?pattern=531&period=0.5&dwell=0.7&wind=0&view=3d';
    const page = await open(query);
    await waitFrames(page, 3);
    expect(new URL(page.url()).search).toBe(query);
    await expect(page.locator('input[name="view"][value="3d"]').isChecked()).resolves.toBe(true);
    await canvasPixels(page, '#view', 'app-531-3d.png');
    // Move the wind slider with the keyboard: the URL follows and a reload keeps it.
    const wind = page.getByLabel('Wind');
    await wind.focus();
    await wind.press('ArrowRight');
    await wind.press('ArrowRight');
    await expect.poll(() => new URL(page.url()).searchParams.get('wind')).toBe('0.2');
    const shared = page.url();
    await page.goto(shared);
    await page.waitForFunction(() => 'cascadeDebug' in globalThis);
    await waitPoliciesSettled(page);
    const settings = await page.evaluate(() =>
      (
        globalThis as unknown as { cascadeDebug: { settings(): Record<string, unknown> } }
      ).cascadeDebug.settings(),
    );
    expect(settings).toMatchObject({
      pattern: '531',
      windMps2: 0.2,
      view: '3d',
      handPeriodS: 0.5,
      dwellRatio: 0.7,
    });
    const snippet = await page.locator('#embed-snippet').inputValue();
    expect(snippet).toContain('embed.html?pattern=531');
    await page.close();
  });

  it('takes Juggling Lab links as they are', async () => {
    const page = await open('?pattern=(4,2x)*;bps=4');
    await expect(page.getByLabel('Siteswap').inputValue()).resolves.toBe('(4,2x)*');
    await expect(page.locator('#f-kind').textContent()).resolves.toBe('sync');
    await expect(page.locator('#f-balls').textContent()).resolves.toBe('3');
    await page.close();
  });

  it('keeps every notice: eight bad parameters give eight, none pushed out', async () => {
    const page = await open('?period=a&dwell=b&wind=c&noise=d&seed=e&speed=f&view=g&trails=h');
    const notices = await page.locator('#notices .notice').allTextContents();
    expect(notices).toHaveLength(8);
    for (const name of ['period', 'dwell', 'wind', 'noise', 'seed', 'speed', 'view', 'trails'])
      expect(notices.filter((n) => n.startsWith(`${name}=`))).toHaveLength(1);
    // The box scrolls rather than growing without end; each notice can still be dismissed.
    await page.locator('#notices .notice button').first().click();
    await expect(page.locator('#notices .notice').count()).resolves.toBe(7);
    await page.close();
  });

  it('shows bad parameters as messages and never as markup', async () => {
    const hostile = '<img src=x onerror="window.__pwned=1">';
    const page = await open(`?pattern=${encodeURIComponent(hostile)}&period=abc&colour=red`);
    const notices = await page.locator('#notices').textContent();
    expect(notices).toContain('period');
    expect(notices).toContain('colour');
    expect(await page.locator('img').count()).toBe(0);
    expect(await page.evaluate(() => (globalThis as { __pwned?: number }).__pwned)).toBeUndefined();
    // The text is shown as typed, with the library's complaint, and the default juggler runs.
    await expect(page.getByLabel('Siteswap').inputValue()).resolves.toBe(hostile);
    expect(await page.locator('.pattern-issue').count()).toBeGreaterThan(0);
    await expect(page.locator('#f-balls').textContent()).resolves.toBe('3');
    await waitFrames(page, 5);
    await page.close();
  });

  it('is keyboard-usable: type a pattern, Enter juggles it', async () => {
    const page = await open('?pattern=3');
    // Tab reaches the pattern input (share button first, then the input).
    let focused = '';
    for (let i = 0; i < 10 && focused !== 'pattern'; i++) {
      await page.keyboard.press('Tab');
      focused = await page.evaluate(() => document.activeElement?.id ?? '');
    }
    expect(focused).toBe('pattern');
    await page.keyboard.press('Control+A');
    await page.keyboard.type('97531');
    await page.keyboard.press('Enter');
    await expect
      .poll(() => page.locator('#f-balls').textContent(), { timeout: BEATS_TIMEOUT_MS })
      .toBe('5');
    await expect.poll(() => new URL(page.url()).searchParams.get('pattern')).toBe('97531');
    // Switched while juggling: the director announces the transition.
    await expect
      .poll(() => page.locator('#f-change').textContent(), { timeout: BEATS_TIMEOUT_MS })
      .toContain('97531');
    await waitFrames(page, 30);
    await page.screenshot({ path: join(RESULTS_DIR, 'app-97531.png') });
    // Every control has an accessible name.
    const unlabelled = await page.evaluate(() =>
      [...document.querySelectorAll('input, select, button, textarea')]
        .filter((el) => {
          const e = el as HTMLInputElement;
          if (e.type === 'radio' || e.type === 'checkbox') return !e.closest('label');
          return (
            !(e.labels && e.labels.length) &&
            !e.getAttribute('aria-label') &&
            !e.textContent?.trim()
          );
        })
        .map((el) => el.id || el.outerHTML.slice(0, 60)),
    );
    expect(unlabelled).toEqual([]);
    await page.close();
  });

  it('adds and removes a ball while juggling', async () => {
    const page = await open('?pattern=3');
    await waitFrames(page, 20);
    await page.getByRole('button', { name: 'Add a ball' }).click();
    // The count changes when the session begins the new pattern, some simulated beats after the
    // click (harness.ts, BEATS_TIMEOUT_MS).
    await expect
      .poll(() => page.locator('#f-balls').textContent(), { timeout: BEATS_TIMEOUT_MS })
      .toBe('4');
    await expect
      .poll(() => page.locator('#f-change').textContent(), { timeout: BEATS_TIMEOUT_MS })
      .toContain('4');
    await page.getByRole('button', { name: 'Remove a ball' }).click();
    await expect
      .poll(() => page.locator('#f-balls').textContent(), { timeout: BEATS_TIMEOUT_MS })
      .toBe('3');
    await page.close();
  });

  it('pause stops simulated time; Step advances exactly one 10 ms step', async () => {
    const page = await open('?pattern=3');
    await waitFrames(page, 10);
    await page.getByRole('button', { name: 'Pause' }).click();
    await waitFrames(page, 3);
    const t0 = (await debugSnapshot(page))!.timeS;
    await waitFrames(page, 10);
    expect((await debugSnapshot(page))!.timeS).toBe(t0);
    await page.getByRole('button', { name: 'Step 10 ms' }).click();
    await waitFrames(page, 3);
    expect((await debugSnapshot(page))!.timeS).toBeCloseTo(t0 + 0.01, 9);
    await expect(
      page.getByRole('button', { name: 'Play' }).getAttribute('aria-pressed'),
    ).resolves.toBe('false');
    await page.close();
  });

  it('the noise slider and the seed restart the juggle, say so, and live in the URL', async () => {
    const page = await open('?pattern=531&controller=reference');
    const debug = (what: 'stats' | 'settings') =>
      page.evaluate(
        (w) =>
          (globalThis as unknown as { cascadeDebug: Record<string, () => unknown> }).cascadeDebug[
            w
          ](),
        what,
      );
    const param = (name: string) => new URL(page.url()).searchParams.get(name);
    const verdict = () => page.locator('#f-verdict').textContent();
    await expect(page.locator('#noise-out').textContent()).resolves.toBe('Human noise ×1');
    await expect(verdict()).resolves.toMatch(/; juggled with human noise ×1, seed 0\.$/);
    expect(param('noise')).toBeNull(); // the default is not written
    await page.getByRole('button', { name: 'Pause' }).click();
    /** 3 s juggled from the fresh start just made (paused, so it stays at 0 s until stepped). */
    const juggled = async () => {
      await waitFrames(page, 2);
      expect((await debugSnapshot(page))!.timeS).toBe(0);
      await page.evaluate(() =>
        (
          globalThis as unknown as { cascadeDebug: { timeSteps(n: number): Promise<number> } }
        ).cascadeDebug.timeSteps(300),
      );
      return { balls: (await debugSnapshot(page))!.balls, stats: await debug('stats') };
    };
    await page.getByRole('button', { name: 'Restart' }).click();
    const human = await juggled();
    await page.getByRole('button', { name: 'Restart' }).click();
    expect(await juggled()).toEqual(human); // the same seed, the same run bit for bit

    const noise = page.locator('#noise');
    await noise.focus();
    await noise.press('Home');
    await expect.poll(() => param('noise')).toBe('0');
    await expect(page.locator('#noise-out').textContent()).resolves.toBe('Perfect machine');
    await expect(verdict()).resolves.toMatch(
      /; juggled by the perfect machine: no execution noise\.$/,
    );
    const perfect = await juggled();
    expect(perfect.balls).not.toEqual(human.balls);
    for (let k = 0; k < 4; k++) await noise.press('ArrowRight'); // 0.25 a step, back to 1
    await expect.poll(() => param('noise')).toBeNull();
    expect(await juggled()).toEqual(human);

    const seed = page.getByLabel('Seed', { exact: true });
    await seed.fill('42');
    await seed.press('Tab');
    await expect.poll(() => param('seed')).toBe('42');
    await expect(verdict()).resolves.toMatch(/seed 42\.$/);
    expect((await juggled()).balls).not.toEqual(human.balls);
    await seed.fill('x1');
    await seed.press('Tab');
    await expect(page.locator('#notices').textContent()).resolves.toContain(
      'Seed “x1” is not a whole number from 0 to 4294967295; still juggling with seed 42.',
    );
    await expect(seed.getAttribute('aria-invalid')).resolves.toBe('true');
    await expect(debug('settings')).resolves.toMatchObject({ noiseScale: 1, seed: 42 });
    await page.getByRole('button', { name: 'New seed' }).click();
    await expect.poll(() => param('seed')).not.toBe('42');
    await expect(seed.getAttribute('aria-invalid')).resolves.toBeNull();
    await expect(seed.inputValue()).resolves.toBe(param('seed'));
    await page.close();

    // A bad noise or seed in a link: one sentence each, the defaults, the rest kept.
    const bad = await open('?pattern=441&noise=9&seed=-1');
    const notices = await bad.locator('#notices').textContent();
    expect(notices).toContain('noise=“9” is outside 0–3× the human noise; using the default.');
    expect(notices).toContain('seed=“-1” is not a whole number from 0 to 4294967295; using 0.');
    await expect(bad.locator('#noise-out').textContent()).resolves.toBe('Human noise ×1');
    await expect(bad.getByLabel('Siteswap').inputValue()).resolves.toBe('441');
    await bad.close();
  });

  it('logged no console errors on any page', () => {
    expect(b.errors).toEqual([]);
  });
});
