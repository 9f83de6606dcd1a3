// The session boundary the page uses: a parsed Pattern in (juggled exactly as its text would be),
// the director's beat clock and the pattern now juggled out.
import { describe, expect, it } from 'vitest';
import { createJugglerSession, type JugglerSession } from '../../src/control/index';
import { createReferencePolicies } from '../../src/control/reference';
import { parseSiteswap } from '../../src/siteswap';
import type { Pattern } from '../../src/siteswap/types';

function parsed(text: string): Pattern {
  const r = parseSiteswap(text);
  if (!r.ok) throw new Error(`${text} should be valid`);
  return r.value;
}

function start(pattern: Pattern | string, handPeriodS = 0.5, dwellRatio = 0.7): JugglerSession {
  const r = createJugglerSession({
    pattern,
    options: { handPeriodS, dwellRatio },
    policies: createReferencePolicies(),
  });
  if (!r.ok) throw new Error(r.message);
  return r.session;
}

async function run(s: JugglerSession, steps: number): Promise<void> {
  for (let i = 0; i < steps; i++) await s.step();
}

describe('the juggler session', () => {
  it('switches while a release the timing noise made late is still owed', async () => {
    // With the human noise and seed 0, the beat due at 7.1 s is executed a step or two before
    // its late release. A switch asked then once planned that ball as due on the executed beat
    // and was refused ("does not fit the balls in play"); every step around it must switch.
    for (let steps = 700; steps <= 720; steps++) {
      const r = createJugglerSession({
        pattern: '3',
        options: { handPeriodS: 0.5, dwellRatio: 0.7, noiseScale: 1, seed: 0 },
        policies: createReferencePolicies(),
      });
      if (!r.ok) throw new Error(r.message);
      await run(r.session, steps);
      expect([steps, r.session.setPattern('531')]).toEqual([steps, { ok: true }]);
    }
  });

  it('takes a parsed pattern and juggles it exactly as its text', async () => {
    const pattern = parsed('531');
    const fromPattern = start(pattern);
    const fromText = start('531');
    expect(fromPattern.currentPattern()).toBe(pattern);
    await run(fromPattern, 150);
    await run(fromText, 150);
    expect(fromPattern.stats()).toEqual(fromText.stats());
    expect(Array.from(fromPattern.snapshot().balls)).toEqual(Array.from(fromText.snapshot().balls));
  });

  it('refuses a pattern this body cannot do, whether parsed or typed', () => {
    for (const pattern of [parsed('[33]33'), '[33]33']) {
      const r = createJugglerSession({ pattern, policies: createReferencePolicies() });
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.message).toMatch(/a hand holds one ball at a time/);
    }
  });

  it('reports the director’s beat clock: beat 0 one dwell after the start', () => {
    const s = start('3', 0.6, 0.5);
    expect(s.clock.beatS).toBe(0.3);
    expect(s.clock.beatZeroS).toBe(0.5 * 0.6);
    expect(s.clock.timeOfBeat(2)).toBeCloseTo(0.9, 12);
    expect(s.clock.beatAtOrBefore(0.29)).toBe(-1);
  });

  it('switches to a parsed pattern, and still parses text with the director’s messages', async () => {
    const s = start('3');
    await run(s, 50);
    const to = parsed('51');
    expect(s.setPattern(to)).toEqual({ ok: true });
    expect(s.currentPattern()).toBe(to);
    expect(s.drainEvents().some((e) => /^pattern switch: 3 -> 51 at beat/.test(e.message))).toBe(
      true,
    );
    const bad = s.setPattern('432');
    expect(bad.ok).toBe(false);
    if (!bad.ok) expect(bad.message).toMatch(/"432" is not valid siteswap/);
  });
});
