// The page's live figures are the current pattern's (src/ui/feasibility/patternStats.ts): counted
// from the session's events they match its books over a fresh start, and after a switch they start
// again, so 3's figures do not carry the throws and errors of the pattern before it.
import { describe, expect, it } from 'vitest';
import type { JugglerSession, SessionEvent } from '../../src/control/session';
import { PatternStats } from '../../src/ui/feasibility/patternStats';
import {
  createSession,
  parsePattern,
  referenceController,
  sessionOptionsOf,
} from '../../src/ui/runtime/jugglerFactory';
import { DEFAULT_SETTINGS } from '../../src/ui/runtime/urlState';

function parsed(text: string) {
  const r = parsePattern(text);
  if (!r.ok) throw new Error(`${text} should be valid`);
  return r.value;
}

async function run(session: JugglerSession, steps: number, sinks: ((e: SessionEvent) => void)[]) {
  for (let i = 0; i < steps; i++) {
    await session.step();
    for (const e of session.drainEvents()) for (const sink of sinks) sink(e);
  }
}

describe('PatternStats', () => {
  it('matches the session’s books over a fresh start, and starts again at a switch', async () => {
    const created = createSession(
      parsed('531'),
      sessionOptionsOf({ ...DEFAULT_SETTINGS, noiseScale: 0 }),
      referenceController(),
    );
    if (!created.ok) throw new Error(created.message);
    const session = created.session;
    const stats = new PatternStats();
    stats.begin();
    await run(session, 500, [(e) => stats.event(e)]);
    const books = session.stats();
    const fresh = stats.figures();
    expect(fresh.throws).toBeGreaterThan(5);
    expect(fresh).toMatchObject({
      throws: books.throws,
      catches: books.catches,
      drops: books.drops,
    });
    expect(fresh.throwVelocityError.mean).toBeCloseTo(books.throwVelocityError.mean, 12);
    expect(fresh.throwVelocityError.max).toBeCloseTo(books.throwVelocityError.max, 12);

    // A switch: the figures are 3's alone from here on.
    expect(session.setPattern(parsed('3')).ok).toBe(true);
    stats.begin();
    const since: SessionEvent[] = [];
    await run(session, 400, [(e) => stats.event(e), (e) => since.push(e)]);
    const after = stats.figures();
    const throwsSince = since.filter((e) => e.kind === 'throw');
    expect(after.throws).toBe(throwsSince.length);
    expect(after.catches).toBe(since.filter((e) => e.kind === 'catch').length);
    expect(after.throws).toBeGreaterThan(0);
    expect(session.stats().throws).toBe(fresh.throws + after.throws);
    const errors = throwsSince.map(
      (e) =>
        Math.hypot(e.achieved![0] - e.wanted![0], e.achieved![1] - e.wanted![1]) /
        Math.hypot(e.wanted![0], e.wanted![1]),
    );
    expect(after.throwVelocityError.max).toBeCloseTo(Math.max(...errors), 12);
    expect(after.throwVelocityError.mean).toBeCloseTo(
      errors.reduce((a, b) => a + b, 0) / errors.length,
      12,
    );
  });
});
