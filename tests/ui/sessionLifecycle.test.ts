// The page's juggler lifecycle without a page: the parsed pattern goes into the session as it is,
// switches and ball changes are followed, refusals and missing policies become notices, and a
// learned policy failing while juggling shows in a notice and on the badge.
import { describe, expect, it } from 'vitest';
import type { Policy } from '../../src/control/policy';
import type { JugglerSession } from '../../src/control/session';
import { createReferencePolicies } from '../../src/control/reference';
import type { Pattern } from '../../src/siteswap/types';
import { parsePattern } from '../../src/ui/runtime/jugglerFactory';
import { controllerBadge } from '../../src/ui/app/learnedPolicies';
import { SessionLifecycle } from '../../src/ui/app/sessionLifecycle';
import { DEFAULT_SETTINGS, type AppSettings } from '../../src/ui/runtime/urlState';

function parsed(text: string): Pattern {
  const r = parsePattern(text);
  if (!r.ok) throw new Error(`${text} should be valid`);
  return r.value;
}

function lifecycle(text: string, controller: AppSettings['controller'] = 'reference') {
  const settings: AppSettings = { ...DEFAULT_SETTINGS, pattern: text, controller };
  const seen = {
    notices: [] as string[],
    started: [] as { session: JugglerSession; pattern: Pattern }[],
    followed: [] as Pattern[],
  };
  const pattern = parsed(text);
  const juggler = new SessionLifecycle(settings, pattern, {
    notice: (m) => seen.notices.push(m),
    started: (session, p) => seen.started.push({ session, pattern: p }),
    followed: (p) => seen.followed.push(p),
  });
  return { settings, seen, pattern, juggler };
}

describe('SessionLifecycle', () => {
  it('starts a session on the parsed pattern it was given', () => {
    const { seen, pattern, juggler } = lifecycle('531');
    juggler.restart();
    expect(seen.started).toHaveLength(1);
    expect(seen.started[0].pattern).toBe(pattern);
    expect(juggler.session).toBe(seen.started[0].session);
    expect(juggler.session?.currentPattern()).toBe(pattern);
    expect(juggler.session?.clock.beatZeroS).toBeCloseTo(
      DEFAULT_SETTINGS.dwellRatio * DEFAULT_SETTINGS.handPeriodS,
      12,
    );
  });

  it('switches to a parsed pattern and follows it into the settings', () => {
    const { settings, seen, juggler } = lifecycle('3');
    juggler.restart();
    const to = parsed('51');
    juggler.switchTo(to);
    expect(seen.followed).toEqual([to]);
    expect(settings.pattern).toBe('51');
    juggler.follow(); // nothing new: no second notice of it
    expect(seen.followed).toHaveLength(1);
  });

  it('Enter on the pattern juggled now is no switch (no "3 -> 3")', async () => {
    const { seen, juggler } = lifecycle('3');
    juggler.restart();
    const session = juggler.session!;
    for (let i = 0; i < 150; i++) await session.step();
    session.drainEvents();
    juggler.switchTo(parsed('3'));
    for (let i = 0; i < 150; i++) await session.step();
    const changes = session.drainEvents().filter((e) => e.kind === 'pattern');
    expect(changes.map((e) => e.message)).toEqual([]);
    expect(juggler.session).toBe(session);
    expect(seen.followed).toEqual([]);
    expect(seen.notices).toEqual([]);
  });

  it('Restart starts the pattern it is given (the field’s), not the one juggled', () => {
    const { settings, seen, juggler } = lifecycle('9');
    juggler.restart();
    const field = parsed('3');
    juggler.restart(field);
    expect(seen.started.map((s) => s.pattern)).toEqual([parsed('9'), field]);
    expect(juggler.session?.currentPattern()).toBe(field);
    expect(settings.pattern).toBe('3');
    // Without one (a setting that needs a fresh start), the pattern juggled starts again.
    juggler.restart();
    expect(seen.started[2].pattern).toBe(field);
  });

  it('says why a switch is refused', () => {
    const { seen, juggler } = lifecycle('3');
    juggler.restart();
    juggler.switchTo(parsed('[33]33'));
    expect(seen.notices).toEqual([
      expect.stringMatching(/^Cannot switch to “\[33\]33” while juggling: .*a hand holds one ball/),
    ]);
    expect(seen.followed).toEqual([]);
  });

  it('adds a ball through the director', () => {
    const { settings, seen, juggler } = lifecycle('3');
    juggler.restart();
    expect(juggler.changeBalls('add')?.normalized).toBe('4');
    juggler.follow();
    expect(seen.followed.map((p) => p.normalized)).toEqual(['4']);
    expect(settings.pattern).toBe('4');
  });

  it('restarts on learned policies when they arrive, and says when they do not', () => {
    const learned = lifecycle('3', 'learned');
    learned.juggler.restart();
    expect(learned.juggler.controllerState()).toEqual({
      active: 'reference',
      wanted: 'learned',
      problem: null,
      loading: true,
      replaced: [],
      replacedWhy: null,
    });
    learned.juggler.policiesLoaded({
      ok: true,
      controller: { kind: 'learned', policies: createReferencePolicies() },
    });
    expect(learned.seen.started).toHaveLength(2);
    expect(learned.juggler.controllerState().active).toBe('learned');

    const missing = lifecycle('3', 'learned');
    missing.juggler.policiesLoaded({ ok: false, message: 'Learned policies not loaded: gone.' });
    expect(missing.seen.notices).toEqual([
      'Learned policies not loaded: gone. The app keeps working with the reference controller.',
    ]);
    expect(missing.juggler.controllerState()).toMatchObject({
      problem: expect.any(String),
      loading: false,
    });
  });

  it('shows a learned policy that fails while juggling in a notice and on the badge', async () => {
    const { seen, juggler } = lifecycle('3', 'learned');
    const reference = createReferencePolicies();
    // A "learned" catch policy that answers NaN: the session hands the catch to the reference.
    const broken: Policy = {
      name: 'learned:catch',
      role: 'catch',
      obsSize: reference.catch.obsSize,
      actionSize: reference.catch.actionSize,
      act: async (_obs, batch) => new Float32Array(batch * reference.catch.actionSize).fill(NaN),
    };
    juggler.policiesLoaded({
      ok: true,
      controller: { kind: 'learned', policies: { catch: broken, throw: reference.throw } },
    });
    const session = juggler.session!;
    const events = [];
    for (let i = 0; i < 100; i++) {
      await session.step();
      events.push(...session.drainEvents());
    }
    // What app.ts does with each frame's events.
    for (const e of events)
      if (e.kind === 'notice' && e.role) juggler.policyReplaced(e.role, e.message);
    expect(seen.notices).toEqual([
      expect.stringMatching(/^The catch policy stopped working at .*learned:catch returned NaN/),
    ]);
    const state = juggler.controllerState();
    expect(state).toMatchObject({ active: 'learned', replaced: ['catch'] });
    expect(controllerBadge(state)).toEqual({
      text: 'learned policies, reference catch (the learned catch failed)',
      controller: 'learned',
      title: seen.notices[0],
    });
    // A fresh start tries the learned policies again: the badge no longer says replaced.
    juggler.restart();
    expect(controllerBadge(juggler.controllerState()).text).toBe('learned policies');
  });

  it('words the badge for each controller state', () => {
    const base = {
      active: 'learned' as const,
      wanted: 'learned' as const,
      problem: null,
      loading: false,
      replaced: [] as ('catch' | 'throw')[],
      replacedWhy: null,
    };
    expect(controllerBadge({ ...base, replaced: ['throw', 'catch'], replacedWhy: 'x' })).toEqual({
      text: 'reference controller (learned policies failed)',
      controller: 'reference',
      title: 'x',
    });
    expect(controllerBadge({ ...base, active: 'reference', problem: 'gone' }).text).toBe(
      'reference controller (learned policies unavailable)',
    );
    expect(controllerBadge({ ...base, active: 'reference', wanted: 'reference' }).text).toBe(
      'reference controller',
    );
  });

  it.each(['0', '[54]'])(
    'a link to %s (valid, not juggleable) leaves one notice and the default juggling',
    (text) => {
      const { settings, seen, juggler } = lifecycle(text);
      juggler.restart();
      expect(seen.notices).toHaveLength(1);
      expect(seen.notices[0]).toMatch(/; juggling 3 instead\.$/);
      expect(juggler.session?.currentPattern().normalized).toBe('3');
      expect(settings.pattern).toBe('3');
      // A second start (the learned policies arriving, Restart) juggles on without a new notice.
      juggler.restart();
      expect(seen.notices).toHaveLength(1);
      expect(seen.started).toHaveLength(2);
    },
  );

  it('falls back to the last good pattern, and Enter with no juggler starts the field’s', () => {
    const { settings, seen, juggler } = lifecycle('531');
    juggler.restart();
    juggler['pattern'] = parsed('[33]');
    juggler.restart();
    expect(seen.notices[0]).toMatch(/multiplex.*; juggling 531 instead\.$/);
    expect(juggler.session?.currentPattern().normalized).toBe('531');
    const idle = lifecycle('0');
    idle.juggler.switchTo(parsed('51'));
    expect(idle.juggler.session?.currentPattern().normalized).toBe('51');
    expect(idle.settings.pattern).toBe('51');
    expect(idle.seen.notices).toEqual([]);
    expect(settings.pattern).toBe('531');
  });
});
