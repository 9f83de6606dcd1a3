// The one seeded random module: its sequences are part of every seeded result (env episodes,
// fixtures), so they are pinned here; a change to them must be deliberate.
import { describe, expect, it } from 'vitest';
import { mulberry32, normal, signedUnit, uniform } from '../../src/sim/random';

describe('random', () => {
  it('mulberry32 gives the reference sequence', () => {
    const r = mulberry32(1);
    expect([r(), r(), r()]).toEqual([0.6270739405881613, 0.002735721180215478, 0.5274470399599522]);
  });

  it('a seed is taken as an unsigned 32-bit integer', () => {
    const a = mulberry32(-1);
    const b = mulberry32(2 ** 32 - 1);
    for (let i = 0; i < 5; i++) expect(a()).toBe(b());
  });

  it('derives uniform, signed and normal draws from one source, one or two draws each', () => {
    const r = mulberry32(7);
    const s = mulberry32(7);
    expect(uniform(r, 2, 5)).toBe(2 + 3 * s());
    expect(signedUnit(r)).toBe(s() * 2 - 1);
    const u1 = s();
    const u2 = s();
    expect(normal(r)).toBe(Math.sqrt(-2 * Math.log(1 - u1)) * Math.cos(2 * Math.PI * u2));
    expect(r()).toBe(s());
  });

  it('normal deviates have mean 0 and variance 1', () => {
    const r = mulberry32(11);
    const xs = Array.from({ length: 20_000 }, () => normal(r));
    const mean = xs.reduce((a, b) => a + b, 0) / xs.length;
    const variance = xs.reduce((a, b) => a + (b - mean) ** 2, 0) / xs.length;
    expect(Math.abs(mean)).toBeLessThan(0.03);
    expect(Math.abs(variance - 1)).toBeLessThan(0.05);
  });
});
