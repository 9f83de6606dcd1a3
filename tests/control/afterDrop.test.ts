// After a drop the juggler goes on (issue 34): with the human noise and the learned policies, 9 and
// 7 drop within seconds; a switch, an added or a removed ball asked then is taken (the juggler
// picks the fallen balls up and starts the pattern afresh) and settles with the pattern's balls.
import { existsSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { loadPolicyFolder } from '../../src/cli/policyFolder';
import { createJugglerSession, type Director } from '../../src/control/index';
import { cascadeSettles, snapshotStage } from './sessionModel';

const HAVE_POLICIES = existsSync('policies/catch.onnx') && existsSync('policies/throw.onnx');

/** A planck session on `pattern` with the learned policies and the human noise (noise 1, seed 0). */
async function noisyLearned(pattern: string): Promise<Director> {
  const loaded = await loadPolicyFolder('policies');
  if (!loaded.ok) throw new Error(loaded.message);
  const r = createJugglerSession({
    pattern,
    options: { noiseScale: 1, seed: 0 },
    policies: loaded.policies,
  });
  if (!r.ok) throw new Error(r.message);
  return r.session;
}

/** Steps until the first drop (at most `maxS` simulated seconds); the drop's time. */
async function untilDrop(s: Director, maxS: number): Promise<number> {
  for (let i = 0; i < maxS * 100 && s.stats().drops === 0; i++) await s.step();
  const at = s.stats().firstDropAt;
  if (at === null) throw new Error(`no drop within ${maxS} s`);
  return at;
}

async function run(s: Director, seconds: number): Promise<void> {
  for (let i = 0; i < seconds * 100; i++) await s.step();
}

describe.skipIf(!HAVE_POLICIES)('after a drop (learned policies, human noise)', () => {
  it.each(['9', '7'])(
    'a switch from %s to 3 after its first drop is taken and settles',
    async (p) => {
      const s = await noisyLearned(p);
      await untilDrop(s, 10);
      s.drainEvents();
      const r = s.setPattern('3');
      expect(r.ok).toBe(true);
      expect(s.currentPattern().normalized).toBe('3');
      // Said in words: the fallen balls are picked up and 3 starts afresh.
      const said = s
        .drainEvents()
        .filter((e) => e.kind === 'pattern')
        .map((e) => e.message)
        .join(' ');
      expect(said).toMatch(
        new RegExp(
          `^pattern switch: ${p} -> 3 at beat \\d+: 1 ball was dropped, so the juggler picks it up and starts 3 afresh$`,
        ),
      );
      const dropsBefore = s.stats().drops;
      await run(s, 6);
      expect(s.faultMessage()).toBeNull();
      expect(s.liveBalls()).toBe(3);
      expect(s.stats().drops).toBe(dropsBefore);
    },
    60_000,
  );

  it('adding and removing a ball after a drop are taken', async () => {
    const s = await noisyLearned('7');
    await untilDrop(s, 10);
    expect(s.addBall()).toMatchObject({ ok: true });
    expect(s.currentPattern().balls).toBe(8);
    await run(s, 1);
    expect(s.removeBall()).toMatchObject({ ok: true });
    expect(s.currentPattern().balls).toBe(7);
    await run(s, 0.5);
    // Back to a pattern the juggler keeps up: the cascade, whatever fell meanwhile (8s thrown
    // before the switch may still fall after it: a second switch to 3 then picks them up).
    await cascadeSettles(snapshotStage(s), 600);
  }, 60_000);
});
