// Model-based testing of the juggler session (fast-check commands): random sequences of pattern
// switches (valid, invalid, unsupported), balls added and removed, wind, restarts with other
// policies and steps, checked against a model of what must hold once the director settles. Runs
// whose balls fall (noise, real hands) check that the juggle goes on: every supported switch and
// ball change is still taken, and at the end a switch to 3 settles with 3 balls on stage.
import fc from 'fast-check';
import { expect } from 'vitest';
import type { Director } from '../../src/control/director/director';
import { BALL_AIRBORNE, BALL_HELD_LEFT, BALL_HELD_RIGHT } from '../../src/sim/snapshot';
import { parseSiteswap } from '../../src/siteswap';

/** A session under test and how many balls its world has on stage (held or in the air). */
export interface Stage {
  session: Director;
  onStage(): number;
}

/** The system under test: the stage now, rebuilt by a restart. */
export interface Real {
  stage: Stage;
  make(pattern: string, policyVariant: number): Stage;
  /** The kinematic world: hands that never miss, so any drop is the director's fault. */
  perfectHands: boolean;
  /** Whether a ball fell in any stage of the run (a restart starts a stage with clean books). */
  sawDrop: boolean;
}

/** A planck session's stage: the balls its snapshot has held or in the air. */
export function snapshotStage(session: Director): Stage {
  const onStage = () => {
    const s = session.snapshot();
    let n = 0;
    for (let i = 0; i < s.ballCount; i++) {
      const st = s.ballState[i];
      if (st === BALL_AIRBORNE || st === BALL_HELD_RIGHT || st === BALL_HELD_LEFT) n++;
    }
    return n;
  };
  return { session, onStage };
}

/** What the session must agree with. */
export interface Model {
  /** The pattern juggled once the director settles: the last accepted switch's target. */
  pattern: string;
  balls: number;
  /** Most balls an added ball may lead to (the session's own cap, read at the start). */
  maxBalls: number;
  /** Whether the wind ever changed under balls already in flight (which may blow them away). */
  windy: boolean;
}

export const VALID = [
  '3',
  '531',
  '97531',
  '5',
  '441',
  '(4,4)',
  '51',
  '744',
  '1',
  '6',
  '7',
  '4',
  '423',
  '53',
  '(4,2x)*',
  '(6x,4)(4,6x)',
  '2',
];
/**
 * Patterns with a held 2 may be refused with a message: the library's shortest transition can ask
 * a hand that holds a ball to take another (2 -> (4,2x)*: "throw 2 (3,+1)!"), which this body
 * cannot do. Every switch between the others must be accepted while no ball has fallen.
 */
export const MAY_REFUSE = new Set(['2', '423', '(4,2x)*']);
/** Notation errors: refused with the parser's message, nothing changes. */
export const INVALID = ['432', '', '5x5', '((', '3a!'];
/** Valid notation this body cannot juggle (no balls, multiplex): refused, nothing changes. */
export const UNSUPPORTED = ['0', '[54]', '[33]3', '00'];

function ballsOf(text: string): number {
  const r = parseSiteswap(text);
  if (!r.ok) throw new Error(`model pattern ${text} should be valid`);
  return r.value.balls;
}

/** Whether the books show a drop or a fault: after one, only the safety checks apply. */
function spoiled(s: Director): boolean {
  return s.stats().drops > 0 || s.faultMessage() !== null;
}

function checkRefusal(r: { ok: boolean; message?: string }): void {
  expect(r.ok).toBe(false);
  if (!r.ok) expect(r.message).toMatch(/\w/);
}

class SetPattern implements fc.AsyncCommand<Model, Real> {
  constructor(readonly text: string) {}
  check = () => true;
  async run(m: Model, r: Real): Promise<void> {
    const s = r.stage.session;
    const before = s.currentPattern().normalized;
    const res = s.setPattern(this.text);
    if (INVALID.includes(this.text) || UNSUPPORTED.includes(this.text)) {
      checkRefusal(res);
      expect(s.currentPattern().normalized).toBe(before);
      return;
    }
    // With every ball where the plan has it, a switch between supported patterns fits; after a
    // drop the juggler picks the fallen balls up and starts afresh: taken all the same.
    if (!MAY_REFUSE.has(this.text) && !MAY_REFUSE.has(m.pattern)) expect(res).toEqual({ ok: true });
    if (!res.ok) expect(res.message).toMatch(/^the transition from /);
    if (res.ok) {
      m.pattern = this.text;
      m.balls = ballsOf(this.text);
    }
  }
  toString = () => `setPattern(${JSON.stringify(this.text)})`;
}

class ChangeBalls implements fc.AsyncCommand<Model, Real> {
  constructor(readonly kind: 'add' | 'remove') {}
  check = () => true;
  async run(m: Model, r: Real): Promise<void> {
    const s = r.stage.session;
    const res = this.kind === 'add' ? s.addBall() : s.removeBall();
    const to = m.balls + (this.kind === 'add' ? 1 : -1);
    if (to < 1 || to > m.maxBalls) {
      checkRefusal(res);
      return;
    }
    // Taken, dropped balls or not (after a drop: a fresh start with one ball more or fewer).
    expect(res).toEqual({ ok: true });
    if (res.ok) {
      m.balls = to;
      m.pattern = s.currentPattern().normalized;
      expect(s.currentPattern().balls).toBe(to);
    }
  }
  toString = () => `${this.kind}Ball()`;
}

class SetWind implements fc.AsyncCommand<Model, Real> {
  constructor(readonly windMps2: number) {}
  check = () => true;
  async run(m: Model, r: Real): Promise<void> {
    r.stage.session.setWind(this.windMps2);
    if (this.windMps2 !== 0) m.windy = true;
  }
  toString = () => `setWind(${this.windMps2})`;
}

class Steps implements fc.AsyncCommand<Model, Real> {
  constructor(readonly n: number) {}
  check = () => true;
  async run(m: Model, r: Real): Promise<void> {
    const s = r.stage.session;
    for (let i = 0; i < this.n; i++) await s.step();
    if (s.stats().drops > 0) r.sawDrop = true;
    // Perfect hands in a still air keep every ball up, whatever was asked of them.
    if (!m.windy && r.perfectHands) expect(s.firstDropDiagnosis()?.message ?? null).toBeNull();
  }
  toString = () => `steps(${this.n})`;
}

/** A fresh start on the pattern the model says is juggled, with another pair of policies. */
class Restart implements fc.AsyncCommand<Model, Real> {
  constructor(readonly policyVariant: number) {}
  check = () => true;
  async run(m: Model, r: Real): Promise<void> {
    r.stage = r.make(m.pattern, this.policyVariant);
    m.windy = false;
    expect(r.stage.session.currentPattern().balls).toBe(m.balls);
  }
  toString = () => `restart(policies ${this.policyVariant})`;
}

/** Winds small enough that a perfect juggler aiming into them keeps every ball. */
const WINDS = [0, 0.1, -0.1];

export function sessionCommands(
  maxCommands = 60,
): fc.Arbitrary<Iterable<fc.AsyncCommand<Model, Real>>> {
  return fc.commands(
    [
      fc.constantFrom(...VALID).map((t) => new SetPattern(t)),
      fc.constantFrom(...INVALID, ...UNSUPPORTED).map((t) => new SetPattern(t)),
      fc.constantFrom<'add' | 'remove'>('add', 'remove').map((k) => new ChangeBalls(k)),
      fc.oneof(
        { arbitrary: fc.constantFrom(...WINDS).map((w) => new SetWind(w)), weight: 3 },
        { arbitrary: fc.integer({ min: 0, max: 2 }).map((v) => new Restart(v)), weight: 1 },
      ),
      fc.integer({ min: 1, max: 60 }).map((n) => new Steps(n)),
      fc.integer({ min: 60, max: 400 }).map((n) => new Steps(n)),
    ],
    { maxCommands, size: 'large' },
  );
}

/**
 * A switch to the cascade is taken and settles with its 3 balls on stage, whatever fell before.
 * A ball already in the air when it was asked may still fall after it (a noisy throw of the old
 * pattern): then the next switch to 3, asked once that ball is down, picks it up and settles.
 */
export async function cascadeSettles(stage: Stage, settleSteps: number): Promise<void> {
  const s = stage.session;
  for (let round = 0; ; round++) {
    const dropsBefore = s.stats().drops;
    expect(s.setPattern('3')).toEqual({ ok: true });
    for (let i = 0; i < settleSteps; i++) await s.step();
    expect(s.faultMessage()).toBeNull();
    expect(s.currentPattern().normalized).toBe('3');
    if (s.stats().drops === dropsBefore) break;
    expect(round, 'balls still fall after a second switch to 3').toBe(0);
  }
  expect(s.liveBalls()).toBe(3);
  expect(stage.onStage()).toBe(3);
}

/**
 * After the commands: let the director settle (every transition thrown, every new ball caught),
 * then, unless a ball fell, the stage holds exactly the pattern's balls; and in every run, the
 * juggle goes on: back to the cascade, with its 3 balls.
 */
export async function settleAndCheck(m: Model, r: Real, settleSteps: number): Promise<void> {
  const s = r.stage.session;
  for (let i = 0; i < settleSteps; i++) await s.step();
  expect(s.faultMessage()).toBeNull();
  expect(s.liveBalls()).toBe(r.stage.onStage());
  if (!spoiled(s)) {
    expect(s.currentPattern().balls).toBe(m.balls);
    expect(r.stage.onStage()).toBe(m.balls);
  }
  await cascadeSettles(r.stage, settleSteps);
}

/** Runs `runs` random command sequences (from the cascade by default); how many saw a ball fall. */
export async function checkSessionModel(
  make: Real['make'],
  opts: {
    runs: number;
    seed: number;
    settleSteps: number;
    perfectHands: boolean;
    /** At most this many commands a run (default 60). */
    maxCommands?: number;
    /** The pattern each run starts on and the steps it juggles before the commands (3, 0). */
    start?: { pattern: string; steps: number };
  },
): Promise<{ dropped: number }> {
  let dropped = 0;
  await fc.assert(
    fc.asyncProperty(sessionCommands(opts.maxCommands), async (cmds) => {
      const start = opts.start ?? { pattern: '3', steps: 0 };
      const real: Real = {
        stage: make(start.pattern, 0),
        make,
        perfectHands: opts.perfectHands,
        sawDrop: false,
      };
      const model: Model = {
        pattern: start.pattern,
        balls: ballsOf(start.pattern),
        maxBalls: real.stage.session.ballLimit().balls,
        windy: false,
      };
      await new Steps(start.steps).run(model, real);
      await fc.asyncModelRun(() => ({ model, real }), cmds);
      if (real.sawDrop || spoiled(real.stage.session)) dropped++;
      await settleAndCheck(model, real, opts.settleSteps);
    }),
    { numRuns: opts.runs, seed: opts.seed },
  );
  return { dropped };
}
