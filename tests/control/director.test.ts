// The director's juggling sequence over a kinematic world with perfect hands: every pattern must
// run without a drop, and a spoiled throw must be diagnosed; no planck physics involved here.
import { describe, expect, it } from 'vitest';
import { Director } from '../../src/control/director/director';
import { createDirectorNotation } from '../../src/control/director/notation';
import { parseSiteswap } from '../../src/siteswap';
import { KinematicWorld, zeroPolicy } from './kinematicWorld';
import { defaultTaskDistribution, longestThrowTimeLeftS } from '../../src/env/tasks';

const SETTINGS = { handPeriodS: 0.5, dwellRatio: 0.7 };

function director(pattern: string, world = new KinematicWorld(), windMps2 = 0) {
  const r = parseSiteswap(pattern);
  if (!r.ok) throw new Error(`bad test pattern ${pattern}`);
  const d = new Director({
    world,
    pattern: r.value,
    policies: {
      catch: zeroPolicy('catch', world.catchObsSize),
      throw: zeroPolicy('throw', world.throwObsSize),
    },
    notation: createDirectorNotation(SETTINGS),
    handPeriodS: SETTINGS.handPeriodS,
    windMps2,
  });
  return { d, world };
}

async function run(d: Director, seconds: number) {
  for (let i = 0; i < Math.round(seconds / 0.01); i++) await d.step();
}

describe('director over perfect hands', () => {
  it.each([
    '3',
    '4',
    '5',
    '7',
    '531',
    '441',
    '51',
    '423',
    '5551',
    '633',
    '744',
    '53',
    '97531',
    '(4,4)',
    '(4,2x)*',
    '(6x,4)(4,6x)',
  ])('juggles %s for 20 s without a drop, one throw per scheduled beat', async (pattern) => {
    const { d, world } = director(pattern);
    await run(d, 20);
    const s = d.stats();
    expect(s.drops).toBe(0);
    expect(d.faultMessage()).toBeNull();
    // Every ball is in play and about one throw happens per non-hold scheduled throw.
    const p = parseSiteswap(pattern);
    if (!p.ok) throw new Error('unreachable');
    expect(d.liveBalls()).toBe(p.value.balls);
    expect(s.throws).toBeGreaterThan(20 * 2 * 0.8 * (p.value.schedule.sync ? 1 : 0.5));
    expect(s.catches).toBeGreaterThan(s.throws - p.value.balls - 1);
    expect(s.throwVelocityError.max).toBeCloseTo(0, 9);
    expect(s.throwAimedError.max).toBeCloseTo(0, 9);
    expect(world.balls.filter((b) => b.state === 'dropped')).toHaveLength(0);
  });

  it('diagnoses throws that are too short', async () => {
    const world = new KinematicWorld();
    world.releaseVyScale = 0.7;
    const { d } = director('5', world);
    await run(d, 4);
    const s = d.stats();
    expect(s.drops).toBeGreaterThan(0);
    const first = d.firstDropDiagnosis();
    expect(first?.cause).toBe('too short');
    expect(first?.message).toMatch(/the 5 thrown by the (right|left) hand at beat \d+/);
  });

  it('aims into a steady wind, and diagnoses a gust that blows balls in the air away', async () => {
    const steady = director('5', new KinematicWorld(), 1.5);
    await run(steady.d, 10);
    expect(steady.d.stats().drops).toBe(0);
    const { d } = director('5');
    await run(d, 3);
    d.setWind(3);
    await run(d, 2);
    expect(d.stats().drops).toBeGreaterThan(0);
    expect(['too wide', 'too narrow']).toContain(d.firstDropDiagnosis()?.cause);
  });

  it('switches between patterns that share a state without a drop', async () => {
    const { d } = director('3');
    await run(d, 3);
    expect(d.setPattern('531')).toEqual({ ok: true });
    await run(d, 6);
    expect(d.currentPattern().normalized).toBe('531');
    expect(d.stats().drops).toBe(0);
    const events = d.drainEvents();
    expect(events.some((e) => e.kind === 'pattern' && /3 -> 531/.test(e.message))).toBe(true);
    // After the switch the right hand throws 5s and 1s.
    const late = events.filter((e) => e.kind === 'throw' && e.timeS > 5);
    expect(new Set(late.map((e) => e.value))).toEqual(new Set([5, 3, 1]));
  });

  it('switches 3 -> 51 -> 97531 -> 3 with the transition throws (adding and storing balls), no drop', async () => {
    const { d } = director('3');
    await run(d, 3);
    // 97531 has 5 balls: two are tossed in, then put away again for the 3.
    for (const [next, balls] of [
      ['51', 3],
      ['97531', 5],
      ['3', 3],
    ] as const) {
      expect(d.setPattern(next)).toEqual({ ok: true });
      await run(d, 5);
      expect(d.liveBalls()).toBe(balls);
    }
    expect(d.stats().drops).toBe(0);
    const text = d
      .drainEvents()
      .filter((e) => e.kind === 'pattern')
      .map((e) => e.message);
    expect(text).toHaveLength(3);
    expect(text[0]).toMatch(/3 -> 51 at beat \d+ \(.*4/);
  });

  it('switches between async and sync patterns: 3 -> (4,4) -> 3 -> (4,2x)* -> 5 -> (6x,4)(4,6x)', async () => {
    const { d } = director('3');
    await run(d, 3);
    for (const [next, balls] of [
      ['(4,4)', 4],
      ['3', 3],
      ['(4,2x)*', 3],
      ['5', 5],
      ['(6x,4)(4,6x)', 5],
    ] as const) {
      expect(d.setPattern(next)).toEqual({ ok: true });
      await run(d, 5);
      expect(d.liveBalls()).toBe(balls);
      expect(d.stats().drops).toBe(0);
    }
    const late = d.drainEvents().filter((e) => e.kind === 'throw' && e.timeS > 25);
    // Both hands throw together on even beats in the last (sync) pattern.
    expect(new Set(late.map((e) => e.value))).toEqual(new Set([6, 4]));
  });

  it('adds balls 3 -> 4 -> 5 -> 6 while juggling (thesis Fig. 11) and removes them again', async () => {
    const { d, world } = director('3');
    await run(d, 3);
    for (const balls of [4, 5, 6]) {
      expect(d.addBall()).toEqual({ ok: true });
      await run(d, 4);
      expect(d.liveBalls()).toBe(balls);
      expect(d.currentPattern().normalized).toBe(String(balls));
    }
    expect(d.stats().drops).toBe(0);
    const inAir = () => world.balls.filter((b) => b.state === 'air' || b.state === 'held').length;
    expect(inAir()).toBe(6);
    for (const balls of [5, 4]) {
      expect(d.removeBall()).toEqual({ ok: true });
      await run(d, 4);
      expect(d.liveBalls()).toBe(balls);
    }
    expect(inAir()).toBe(4);
    expect(world.balls.filter((b) => b.state === 'stored')).toHaveLength(2);
    expect(d.stats().drops).toBe(0);
    const kinds = d.drainEvents().map((e) => e.kind);
    expect(kinds.filter((k) => k === 'ball-added')).toHaveLength(3);
    expect(kinds.filter((k) => k === 'ball-removed')).toHaveLength(2);
  });

  it('refuses a multiplex and an invalid pattern with a message', () => {
    const { d } = director('3');
    const m = d.setPattern('[33]33');
    expect(m.ok).toBe(false);
    expect(!m.ok && m.message).toMatch(/holds one ball at a time/);
    const bad = d.setPattern('432');
    expect(bad.ok).toBe(false);
    expect(!bad.ok && bad.message).toMatch(/"432" is not valid siteswap/);
  });
});

describe('the throw window', () => {
  it("holds a ball through a slow tempo's long dwell: the throw is never handed more time than it trained on", async () => {
    const settings = { handPeriodS: 1.0, dwellRatio: 0.9 };
    const world = new KinematicWorld();
    const left: number[] = [];
    const throwPolicy = zeroPolicy('throw', world.throwObsSize);
    const recording = {
      ...throwPolicy,
      act: async (obs: Float32Array, batch: number) => {
        for (let i = 0; i < batch; i++) left.push(obs[i * world.throwObsSize]);
        return throwPolicy.act(obs, batch);
      },
    };
    const r = parseSiteswap('744');
    if (!r.ok) throw new Error('bad test pattern');
    const d = new Director({
      world,
      pattern: r.value,
      policies: { catch: zeroPolicy('catch', world.catchObsSize), throw: recording },
      notation: createDirectorNotation(settings),
      handPeriodS: settings.handPeriodS,
      windMps2: 0,
    });
    await run(d, 20);
    expect(d.stats().drops).toBe(0);
    const window = longestThrowTimeLeftS(defaultTaskDistribution(), world.dtS);
    // The dwell is 0.9 s here; the throw env's episodes start with at most ~0.5 s left.
    expect(window).toBeLessThan(0.6);
    expect(Math.max(...left)).toBeLessThanOrEqual(window + 1e-6);
    expect(Math.max(...left)).toBeGreaterThan(window - 0.011);
  });
});
