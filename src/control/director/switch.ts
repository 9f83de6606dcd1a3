// Planning a pattern switch, without touching the juggle: the transition throws as plan segments,
// a dry run over the balls in play (every beat has its ball, one ball per hand, the new pattern's
// state reached), and whether a ball already in the air would land in a hand still busy.
import type { Pattern } from '../../siteswap/types';
import { patternSegment, runPlan, ThrowPlan, type BallSlot, type PlanSegment } from './plan';
import { startupPlan } from './startup';
import type { DirectorTransition } from './transition';

export interface SwitchRequest {
  /** The plan the switch cuts (the running one, or the one before a switch it replaces). */
  basePlan: ThrowPlan;
  from: Pattern;
  to: Pattern;
  /** First beat of the switch: a period boundary of the running pattern. */
  startBeat: number;
  /** The library's transition throws from `from` to `to`, started on `startBeat`'s parity. */
  transition: DirectorTransition;
  /** Where every ball in play is due next. */
  slots: readonly BallSlot[];
  /** The next beat not yet executed: the dry run starts there. */
  fromBeat: number;
}

export type SwitchPlan =
  | {
      ok: true;
      segments: PlanSegment[];
      /** The plan as it would be after the switch (a copy). */
      trial: ThrowPlan;
      /** New balls the transition needs: in which hand, on which beat. */
      added: BallSlot[];
      text: string;
      beats: number;
      throwValues: number[];
    }
  | { ok: false; message: string };

/** The transition throws as a plan segment, then the new pattern, checked over the balls in play. */
export function planSwitch(req: SwitchRequest): SwitchPlan {
  const { from, to, startBeat } = req;
  const tr = req.transition;
  if (!tr.ok) return { ok: false, message: tr.message };
  const segments: PlanSegment[] = [];
  if (tr.beats > 0)
    segments.push({
      label: `transition ${from.normalized} -> ${to.normalized}`,
      startBeat,
      period: tr.beats,
      repeats: 1,
      // Hands as the library wrote them (it already alternates async beats from startParity).
      sync: true,
      throws: tr.throws
        .filter((t) => t.value > 0 || t.event === 'remove')
        .map((t) => ({
          beat: t.beat,
          hand: t.hand,
          value: t.value,
          dest: t.dest,
          store: t.event === 'remove' ? true : undefined,
        })),
    });
  const toStart = startBeat + tr.beats;
  if (to.schedule.sync && toStart % 2 !== 0)
    return {
      ok: false,
      message: `the transition from ${from.normalized} to ${to.normalized} would start the sync pattern on an odd beat`,
    };
  segments.push(patternSegment(to, toStart));
  // Dry run on a copy of the plan: which slots are left when the new pattern starts?
  const trial = req.basePlan.clone();
  trial.switchAt(
    startBeat,
    segments.map((s) => ({ ...s })),
  );
  const added: BallSlot[] = tr.throws
    .filter((t) => t.event === 'add')
    .map((t) => ({ hand: t.hand, beat: startBeat + t.beat }));
  const now = runPlan(trial, [...req.slots, ...added], req.fromBeat, toStart);
  const wanted = startupPlan(new ThrowPlan(patternSegment(to, toStart)), to.maxThrow + 2, toStart);
  const wantedSlots = [
    ...wanted.held.map((h) => ({ hand: h.hand, beat: h.beat })),
    ...wanted.fed.map((f) => ({ hand: f.dest, beat: f.landBeat })),
  ];
  const key = (s: BallSlot) => `${s.hand}@${s.beat}`;
  const have = new Map<string, number>();
  for (const s of now.slots) have.set(key(s), (have.get(key(s)) ?? 0) + 1);
  let missing = 0;
  for (const s of wantedSlots) {
    const c = have.get(key(s)) ?? 0;
    if (c > 0) have.set(key(s), c - 1);
    else missing++;
  }
  const extra = [...have.values()].reduce((a, b) => a + b, 0);
  if (now.problems.length > 0 || extra > 0 || missing > 0)
    return {
      ok: false,
      message: `the transition from ${from.normalized} to ${to.normalized} does not fit the balls in play${
        now.problems.length > 0 ? ` (beat ${now.problems[0].beat}: ${now.problems[0].message})` : ''
      }`,
    };
  return {
    ok: true,
    segments,
    trial,
    added,
    text: tr.text,
    beats: tr.beats,
    throwValues: tr.throws.map((t) => t.value),
  };
}

/** A ball already in the air: the hand it goes to, its landing beat and when it comes down, s. */
export interface AirborneBall extends BallSlot {
  catchTimeS: number;
}

/**
 * Whether a ball already on its way would come down in a hand that, under the new plan, still holds
 * the ball of its previous beat (a hand throwing on two beats running, as after a sync pair with
 * `!`): its flight was fixed before the switch, so it cannot be made to wait. Returns the beat.
 */
export function busyHandLanding(
  trial: ThrowPlan,
  startBeat: number,
  airborne: readonly AirborneBall[],
  timeOfBeat: (beat: number) => number,
): number | null {
  for (const b of airborne) {
    const before = trial.entryFor(b.beat - 1, b.hand);
    if (before && before.beat >= startBeat && b.catchTimeS < timeOfBeat(before.beat)) return b.beat;
  }
  return null;
}
