// Policy loading in the page: a missing, corrupt or mismatched policy file gives a clear message
// and the app keeps juggling on the reference controller, with the badge saying so; a policy that
// fails while juggling hands its role to the reference. Files are substituted with Playwright
// routes, so this runs whether or not trained policies are committed.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ACTION_SIZE } from '../../src/env/actions';
import { CATCH_OBS_SIZE, THROW_OBS_SIZE } from '../../src/env/observations';
import { currentEnvSpec } from '../../src/env/spec';
import { fixtureMetadata, linearTanhModel, nanModel } from './onnxFixture';
import { openBrowser, waitFrames, type BrowserSession } from './harness';

let b: BrowserSession;

beforeAll(async () => {
  b = await openBrowser();
});

afterAll(async () => {
  await b?.close();
});

function metadata(role: string, envSpecHash: string): string {
  return JSON.stringify(fixtureMetadata(role as 'catch' | 'throw', envSpecHash));
}

async function openWith(files: Record<string, string | Buffer>): Promise<Page> {
  const page = await b.context.newPage();
  await page.route('**/policies/**', async (route) => {
    const name = new URL(route.request().url()).pathname.split('/').pop() ?? '';
    if (name === 'manifest.json')
      return route.fulfill({
        contentType: 'application/json',
        body: JSON.stringify({ files: Object.keys(files) }),
      });
    const body = files[name];
    if (body === undefined) return route.fulfill({ status: 404, body: 'not found' });
    return route.fulfill({
      contentType: name.endsWith('.json') ? 'application/json' : 'application/octet-stream',
      body,
    });
  });
  await page.goto(`${b.baseUrl}?pattern=3`);
  await page.waitForFunction(() => 'cascadeDebug' in globalThis);
  return page;
}

async function badgeAndNotices(page: Page): Promise<{ badge: string; notices: string }> {
  await expect
    .poll(() => page.locator('#controller-badge').textContent(), { timeout: 30_000 })
    .toContain('unavailable');
  return {
    badge: (await page.locator('#controller-badge').textContent()) ?? '',
    notices: (await page.locator('#notices').textContent()) ?? '',
  };
}

describe('policy loading', () => {
  it('missing policies: says which files, keeps juggling on the reference controller', async () => {
    const page = await openWith({});
    const { badge, notices } = await badgeAndNotices(page);
    expect(badge).toBe('reference controller (learned policies unavailable)');
    expect(notices).toContain('policies/catch.onnx');
    expect(notices).toContain('not in this build');
    await waitFrames(page, 10);
    expect(
      await page.evaluate(() =>
        (
          globalThis as unknown as { cascadeDebug: { controller(): string } }
        ).cascadeDebug.controller(),
      ),
    ).toBe('reference');
    await page.close();
  });

  it('corrupt model bytes: names the file and what onnxruntime-web said', async () => {
    const hash = currentEnvSpec().sha256;
    const page = await openWith({
      'catch.json': metadata('catch', hash),
      'throw.json': metadata('throw', hash),
      'catch.onnx': Buffer.from('this is not an onnx model'),
      'throw.onnx': Buffer.from('neither is this'),
    });
    const { notices } = await badgeAndNotices(page);
    expect(notices).toMatch(/policies\/(catch|throw)\.onnx could not be used/);
    expect(notices).toContain('cannot load the model');
    // The complaint comes from inside onnxruntime's wasm, so the page's CSP let the wasm run.
    expect(notices).toContain('protobuf parsing failed');
    await waitFrames(page, 10);
    await page.close();
  });

  it('a model trained on another env spec is refused, and says so', async () => {
    const page = await openWith({
      'catch.json': metadata('catch', 'deadbeef'),
      'throw.json': metadata('throw', 'deadbeef'),
      'catch.onnx': Buffer.from([0]),
      'throw.onnx': Buffer.from([0]),
    });
    const { notices } = await badgeAndNotices(page);
    expect(notices).toContain('trained on env spec deadbeef');
    await page.close();
  });

  it('a loadable model: the badge says learned and the juggler steps through onnxruntime-web', async () => {
    const hash = currentEnvSpec().sha256;
    const errorsBefore = b.errors.length;
    const page = await openWith({
      'catch.json': metadata('catch', hash),
      'throw.json': metadata('throw', hash),
      'catch.onnx': Buffer.from(linearTanhModel(CATCH_OBS_SIZE, ACTION_SIZE, 1)),
      'throw.onnx': Buffer.from(linearTanhModel(THROW_OBS_SIZE, ACTION_SIZE, 2)),
    });
    await expect
      .poll(() => page.locator('#controller-badge').textContent(), { timeout: 30_000 })
      .toBe('learned policies');
    type Dbg = { cascadeDebug: { controller(): string; stats(): { simSeconds: number } | null } };
    const controller = await page.evaluate(() =>
      (globalThis as unknown as Dbg).cascadeDebug.controller(),
    );
    expect(controller).toBe('learned');
    // The session restarted on the learned policies; simulated time moves on through ORT queries.
    const t0 = (await page.evaluate(() => (globalThis as unknown as Dbg).cascadeDebug.stats()))!
      .simSeconds;
    await waitFrames(page, 20);
    const t1 = (await page.evaluate(() => (globalThis as unknown as Dbg).cascadeDebug.stats()))!
      .simSeconds;
    expect(t1).toBeGreaterThan(t0);
    expect(b.errors.slice(errorsBefore)).toEqual([]);
    await page.close();
  });

  it('a throw model served as catch.onnx is refused with both shapes', async () => {
    const hash = currentEnvSpec().sha256;
    const page = await openWith({
      'catch.json': metadata('catch', hash),
      'throw.json': metadata('throw', hash),
      'catch.onnx': Buffer.from(linearTanhModel(THROW_OBS_SIZE, ACTION_SIZE, 2)),
      'throw.onnx': Buffer.from(linearTanhModel(THROW_OBS_SIZE, ACTION_SIZE, 2)),
    });
    const { badge, notices } = await badgeAndNotices(page);
    expect(badge).toBe('reference controller (learned policies unavailable)');
    expect(notices).toContain(
      `policies/catch.onnx could not be used: catch policy: the model's input obs is [batch, ${THROW_OBS_SIZE}]`,
    );
    await page.close();
  });

  it('metadata for the other role is refused, and says which role', async () => {
    const hash = currentEnvSpec().sha256;
    const page = await openWith({
      'catch.json': JSON.stringify({ ...fixtureMetadata('catch', hash), role: 'throw' }),
      'throw.json': metadata('throw', hash),
      'catch.onnx': Buffer.from(linearTanhModel(CATCH_OBS_SIZE, ACTION_SIZE, 1)),
      'throw.onnx': Buffer.from(linearTanhModel(THROW_OBS_SIZE, ACTION_SIZE, 2)),
    });
    const { notices } = await badgeAndNotices(page);
    expect(notices).toContain('the metadata is for the "throw" role, expected "catch"');
    await page.close();
  });

  it('a catch policy answering NaN hands the catch to the reference, and juggling goes on', async () => {
    const hash = currentEnvSpec().sha256;
    const errorsBefore = b.errors.length;
    const page = await openWith({
      'catch.json': metadata('catch', hash),
      'throw.json': metadata('throw', hash),
      'catch.onnx': Buffer.from(nanModel(CATCH_OBS_SIZE, ACTION_SIZE)),
      'throw.onnx': Buffer.from(linearTanhModel(THROW_OBS_SIZE, ACTION_SIZE, 2)),
    });
    const badge = page.locator('#controller-badge');
    await expect
      .poll(() => badge.textContent(), { timeout: 30_000 })
      .toBe('learned policies, reference catch (the learned catch failed)');
    await expect(badge.getAttribute('data-replaced')).resolves.toBe('catch');
    await expect(page.locator('#notices').textContent()).resolves.toMatch(
      /The catch policy stopped working at .*reference controller catches from now on/,
    );
    type Dbg = { cascadeDebug: { stats(): { simSeconds: number } | null } };
    const simSeconds = async (): Promise<number> =>
      (await page.evaluate(() => (globalThis as unknown as Dbg).cascadeDebug.stats()))!.simSeconds;
    const t0 = await simSeconds();
    await waitFrames(page, 20);
    expect(await simSeconds()).toBeGreaterThan(t0);
    expect(b.errors.slice(errorsBefore)).toEqual([]);
    await page.close();
  });

  it('shows loading progress while the models download', async () => {
    const hash = currentEnvSpec().sha256;
    const page = await b.context.newPage();
    // Hold the model responses so the progress bar is visible, then let them through.
    let release: () => void = () => {};
    const held = new Promise<void>((ok) => (release = ok));
    await page.route('**/policies/**', async (route) => {
      const name = new URL(route.request().url()).pathname.split('/').pop() ?? '';
      if (name === 'manifest.json')
        return route.fulfill({
          contentType: 'application/json',
          body: JSON.stringify({ files: ['catch.json', 'throw.json', 'catch.onnx', 'throw.onnx'] }),
        });
      if (name.endsWith('.json'))
        return route.fulfill({ body: metadata(name.replace('.json', ''), hash) });
      await held;
      return route.fulfill({ body: Buffer.alloc(1000) });
    });
    await page.goto(`${b.baseUrl}?pattern=3`);
    await expect.poll(() => page.locator('#policy-loading').isVisible()).toBe(true);
    await expect(page.getByLabel('Loading learned policies').count()).resolves.toBe(1);
    release();
    await expect
      .poll(() => page.locator('#policy-loading').isVisible(), { timeout: 30_000 })
      .toBe(false);
    await page.close();
  });
});
