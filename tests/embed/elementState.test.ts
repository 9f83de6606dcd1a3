// <cascade-juggler>'s decisions without a browser (src/embed/elementState.ts): `policies` alone
// selects the learned controller (docs/app.md), and the roles the reference controller took over
// while juggling, for the badge.
import { describe, expect, it } from 'vitest';
import type { SessionEvent } from '../../src/control/session';
import { elementBadge, elementSettings, takeOverRoles } from '../../src/embed/elementState';

function settingsOf(attrs: Record<string, string>) {
  return elementSettings((name) => attrs[name] ?? null);
}

describe('<cascade-juggler> settings', () => {
  it('uses the learned controller when policies= names a folder', () => {
    expect(settingsOf({ pattern: '531', policies: './policies/' }).settings.controller).toBe(
      'learned',
    );
  });

  it('stays on the reference without policies=, or when controller=reference says so', () => {
    expect(settingsOf({ pattern: '531' }).settings.controller).toBe('reference');
    expect(settingsOf({ policies: '' }).settings.controller).toBe('reference');
    expect(
      settingsOf({ policies: './policies/', controller: 'reference' }).settings.controller,
    ).toBe('reference');
  });

  it('checks the other attributes by the URL rules', () => {
    const r = settingsOf({ period: 'fast', pattern: '97531' });
    expect(r.settings.pattern).toBe('97531');
    expect(r.notices).toEqual([expect.stringMatching(/^period=.*not a number/)]);
  });

  it('juggles with the human noise unless noise= and seed= say otherwise, checked the same way', () => {
    expect(settingsOf({ pattern: '531' }).settings).toMatchObject({ noiseScale: 1, seed: 0 });
    expect(settingsOf({ noise: '0', seed: '9' })).toEqual({
      settings: expect.objectContaining({ noiseScale: 0, seed: 9 }),
      notices: [],
    });
    const bad = settingsOf({ noise: '12', seed: '-4', pattern: '441' });
    expect(bad.settings).toMatchObject({ pattern: '441', noiseScale: 1, seed: 0 });
    expect(bad.notices).toEqual([
      'noise=“12” is outside 0–3× the human noise; using the default.',
      'seed=“-4” is not a whole number from 0 to 4294967295; using 0.',
    ]);
  });
});

describe('<cascade-juggler> badge', () => {
  const notice = (role: 'catch' | 'throw'): SessionEvent => ({
    timeS: 1,
    kind: 'notice',
    role,
    message: `the ${role} failed`,
  });

  it('collects the roles taken over and their notices', () => {
    const throwEvent: SessionEvent = { timeS: 1, kind: 'throw', message: 'throw' };
    expect(takeOverRoles([], [throwEvent])).toEqual({ roles: [], notices: [] });
    const first = takeOverRoles([], [throwEvent, notice('catch')]);
    expect(first).toEqual({ roles: ['catch'], notices: ['the catch failed'] });
    expect(takeOverRoles(first.roles, [notice('throw'), notice('catch')]).roles).toEqual([
      'catch',
      'throw',
    ]);
  });

  it('says which role runs on the reference', () => {
    expect(elementBadge('learned', [])).toBe('learned');
    expect(elementBadge('learned', ['throw'])).toBe('learned (reference throw)');
    expect(elementBadge('learned', ['catch', 'throw'])).toBe('reference');
    expect(elementBadge('reference', [])).toBe('reference');
  });
});
