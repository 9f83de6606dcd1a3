// Policies under supervision (src/control/supervisedPolicy.ts) in a real session: a learned policy
// that throws, answers NaN or the wrong number of values is replaced by the reference controller
// for its role at once, the session says so (a 'notice' event, policyNotices()), and the juggle
// goes on; a policy that works is left alone.
import { describe, expect, it } from 'vitest';
import { createJugglerSession } from '../../src/control/index';
import type { Policy } from '../../src/control/policy';
import { createReferencePolicies } from '../../src/control/reference';
import { actionProblem } from '../../src/control/supervisedPolicy';
import { judgeJuggle } from '../../src/control/verdictRun';

/** The reference policy of `role` under another name, answering `answer(actions, query)` after `goodQueries`. */
function faulty(
  role: 'catch' | 'throw',
  goodQueries: number,
  answer: (actions: Float32Array) => Float32Array,
): Policy {
  const inner = createReferencePolicies()[role];
  let queries = 0;
  return {
    name: `learned:${role}`,
    role,
    obsSize: inner.obsSize,
    actionSize: inner.actionSize,
    async act(obs, batch) {
      const actions = await inner.act(obs, batch);
      return queries++ < goodQueries ? actions : answer(actions);
    },
  };
}

const nan = (a: Float32Array) => a.map((v, k) => (k === 1 ? NaN : v));

function session(policies: { catch: Policy; throw: Policy }) {
  const r = createJugglerSession({ pattern: '3', policies });
  if (!r.ok) throw new Error(r.message);
  return r.session;
}

describe('a supervised policy', () => {
  it('that answers NaN is replaced by the reference at once, with one notice', async () => {
    const s = session({ catch: faulty('catch', 20, nan), throw: createReferencePolicies().throw });
    const events = [];
    for (let i = 0; i < 300; i++) {
      await s.step();
      events.push(...s.drainEvents());
    }
    const notices = events.filter((e) => e.kind === 'notice');
    expect(notices).toHaveLength(1);
    expect(notices[0].message).toMatch(
      /^The catch policy stopped working at \d+\.\d\d s \(learned:catch returned NaN as value 2 of \d+\); the reference controller catches from now on\.$/,
    );
    expect(s.policyNotices()).toEqual([
      expect.objectContaining({
        role: 'catch',
        policy: 'learned:catch',
        replacement: 'reference:catch',
        timeS: notices[0].timeS,
      }),
    ]);
    expect(s.faultMessage()).toBeNull();
    expect(s.stats().drops).toBe(0);
  });

  it('that throws or gives the wrong number of values is replaced too', async () => {
    const throwing = faulty('throw', 0, () => {
      throw new Error('wasm aborted');
    });
    const short = faulty('catch', 0, (a) => a.subarray(0, 1));
    const s = session({ catch: short, throw: throwing });
    for (let i = 0; i < 200; i++) await s.step();
    const byRole = Object.fromEntries(s.policyNotices().map((n) => [n.role, n.problem]));
    expect(byRole.throw).toBe('learned:throw failed: wasm aborted');
    expect(byRole.catch).toMatch(/^learned:catch returned 1 value for \d × 3$/);
    expect(s.stats().drops).toBe(0);
  });

  it('that works leaves no notice', async () => {
    const s = session({
      catch: faulty('catch', Infinity, nan),
      throw: createReferencePolicies().throw,
    });
    for (let i = 0; i < 200; i++) await s.step();
    expect(s.drainEvents().filter((e) => e.kind === 'notice')).toEqual([]);
    expect(s.policyNotices()).toEqual([]);
  });

  it('checks length and finiteness of an answer', () => {
    const p = createReferencePolicies().catch;
    expect(actionProblem(p, new Float32Array(6), 2)).toBeNull();
    expect(actionProblem(p, new Float32Array(3), 2)).toBe(
      'reference:catch returned 3 values for 2 × 3',
    );
    expect(actionProblem(p, Float32Array.of(0, Infinity, 0), 1)).toBe(
      'reference:catch returned Infinity as value 2 of 3',
    );
    expect(actionProblem(p, undefined, 1)).toMatch(/returned undefined/);
  });

  it('puts the replacement in the juggle report', async () => {
    const report = await judgeJuggle({
      patterns: ['3'],
      eachS: 2,
      totalS: 2,
      options: { handPeriodS: 0.5, dwellRatio: 0.7, windMps2: 0 },
      policies: { catch: faulty('catch', 5, nan), throw: createReferencePolicies().throw },
      controller: 'learned',
      nowMs: () => 0,
    });
    expect(report.verdict).toBe('sustained');
    expect(report.policyNotices.map((n) => [n.role, n.policy])).toEqual([
      ['catch', 'learned:catch'],
    ]);
    expect(report.reasons).toContain(report.policyNotices[0].message);
  });
});
