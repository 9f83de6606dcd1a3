// The one seeded random module: everything that draws (episode sampling, benchmarks, test
// fixtures) takes its numbers from `mulberry32` and the derived draws below, so a seed means
// the same sequence everywhere. No DOM, no three.js: the core and the tools may import it.

/** A source of uniform floats in [0, 1). */
export type Rng = () => number;

/** Mulberry32: a small deterministic PRNG (32-bit state) returning floats in [0, 1). */
export function mulberry32(seed: number): Rng {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Uniform in [lo, hi): `lo + (hi - lo) · u`, one draw. */
export function uniform(rng: Rng, lo: number, hi: number): number {
  return lo + (hi - lo) * rng();
}

/** Uniform in [-1, 1): `2u - 1`, one draw (random actions). */
export function signedUnit(rng: Rng): number {
  return rng() * 2 - 1;
}

/**
 * A standard normal deviate by Box-Muller (the cosine branch only), two draws: the first gives
 * the radius (as 1 - u, so never log 0), the second the angle.
 */
export function normal(rng: Rng): number {
  return Math.sqrt(-2 * Math.log(1 - rng())) * Math.cos(2 * Math.PI * rng());
}
