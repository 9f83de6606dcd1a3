// Planning a pattern switch, without touching the juggle: where the balls in play are due, the
// transition throws as plan segments, a dry run over those balls (every beat has its ball, one ball
// per hand, the new pattern's state reached), whether a ball already in the air would land in a
// hand still busy, and the period boundary the switch fits at. The director commits the result.
import type { Pattern } from '../../siteswap/types';
import type { BallBook, BallsInPlay, PendingFeed } from './balls';
import {
  patternSegment,
  runPlan,
  ThrowPlan,
  type BallSlot,
  type PlannedThrow,
  type PlanSegment,
} from './plan';
import { startupPlan } from './startup';
import type { DirectorTransition } from './transition';

/** A switch that does not fit at the next period boundary is tried at this many boundaries. */
const SWITCH_BOUNDARY_TRIES = 4;

/**
 * A committed switch whose first beat is still ahead: a newer request replaces it (so quick
 * changes never queue up), undoing its plan and taking back the balls it tossed in.
 */
export interface PendingSwitch {
  startBeat: number;
  planBefore: ThrowPlan;
  patternBefore: Pattern;
  /** The new balls it feeds in (spawned ones carry their ball id in record.ball). */
  feeds: PendingFeed[];
}

/**
 * The pending switch if a new one may replace it: none of its beats has come (the next beat,
 * being prepared, is never changed) and none of its new balls has been caught yet.
 */
export function replaceableSwitch(
  pending: PendingSwitch | null,
  nextBeat: number,
  balls: BallsInPlay,
): PendingSwitch | null {
  if (!pending || pending.startBeat < nextBeat + 1) return null;
  for (const f of pending.feeds) {
    if (f.record.ball < 0) continue;
    const book = balls.get(f.record.ball);
    if (book && book.status !== 'air') return null;
  }
  return pending;
}

/**
 * The throw an executed beat still owes a ball (a release the timing noise made late, or a late
 * catch to be thrown on), or null: the director's hands know.
 */
export type OwedThrow = (ball: BallBook) => PlannedThrow | null;

/** Where every ball in play is due next, for the plan checks (leaving out `without`'s balls). */
export function ballSlots(
  balls: BallsInPlay,
  nextBeat: number,
  owedThrow: OwedThrow,
  without: readonly PendingFeed[] = [],
): BallSlot[] {
  const skip = new Set(without.map((f) => f.record));
  const slots: BallSlot[] = [];
  for (const b of balls.all()) {
    if (!(b.status === 'air' || b.status === 'held') || (b.last && skip.has(b.last))) continue;
    // A 1 released early for a beat not executed yet is still that beat's ball, for the plan.
    const early = b.status === 'air' && b.last && !b.last.fed && b.last.beat >= nextBeat;
    // A ball whose beat has been executed but not yet thrown (a release the timing noise made
    // late, or a late catch to be thrown on) is, for the plan, where that throw will take it.
    const owed = owedThrow(b);
    slots.push(
      early
        ? { hand: b.last!.hand, beat: b.last!.beat }
        : owed
          ? { hand: owed.dest, beat: owed.landBeat }
          : { hand: b.hand, beat: b.dueBeat },
    );
  }
  for (const f of balls.feeds)
    if (!skip.has(f.record))
      slots.push({ hand: f.record.dest, beat: f.record.beat + f.record.value });
  return slots;
}

/**
 * Balls whose flight is already fixed (in the air, fed in later, or held for a throw the timing
 * noise delayed: `owedCatchTimeS` says when that one comes down), leaving out `without`'s.
 */
export function airborneBalls(
  balls: BallsInPlay,
  owedThrow: OwedThrow,
  owedCatchTimeS: (owed: PlannedThrow) => number,
  without: readonly PendingFeed[] = [],
): AirborneBall[] {
  const skip = new Set(without.map((f) => f.record));
  const out: AirborneBall[] = [];
  for (const b of balls.all()) {
    if (b.last && skip.has(b.last)) continue;
    if (b.status === 'air') out.push({ hand: b.hand, beat: b.dueBeat, catchTimeS: b.catchTimeS });
    // A release the timing noise delayed: its throw is fixed, only not made yet.
    const d = b.status === 'held' ? owedThrow(b) : null;
    if (d) out.push({ hand: d.dest, beat: d.landBeat, catchTimeS: owedCatchTimeS(d) });
  }
  for (const f of balls.feeds)
    if (!skip.has(f.record))
      out.push({
        hand: f.record.dest,
        beat: f.record.beat + f.record.value,
        catchTimeS: f.record.releaseTimeS + f.record.plannedFlightS,
      });
  return out;
}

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

export interface SwitchSearch {
  /** The plan the switch cuts (the running one, or the one before a switch it replaces). */
  basePlan: ThrowPlan;
  from: Pattern;
  to: Pattern;
  /** The next beat not yet executed (being prepared: the switch starts after it). */
  nextBeat: number;
  /** Where every ball in play is due next (ballSlots). */
  slots: readonly BallSlot[];
  /** The balls whose flight is already fixed (airborneBalls). */
  airborne: readonly AirborneBall[];
  /** The library's transition from `from` to `to`, started on a beat of this parity. */
  transition(startParity: 0 | 1): DirectorTransition;
  timeOfBeat(beat: number): number;
}

export type FoundSwitch =
  | { ok: true; startBeat: number; plan: Extract<SwitchPlan, { ok: true }> }
  | { ok: false; message: string };

/**
 * The first period boundary of the running pattern after the next beat where the switch fits, or
 * a later one when it does not fit there (a ball already in the air would land in a hand still
 * busy, a hand would hold two balls): at least SWITCH_BOUNDARY_TRIES boundaries, and every one up
 * to the last landing of a ball in flight. When none fits, the first reason.
 */
export function findSwitch(s: SwitchSearch): FoundSwitch {
  const { basePlan, from, to, nextBeat, airborne } = s;
  const lastLanding = Math.max(nextBeat, ...airborne.map((b) => b.beat));
  let startBeat = basePlan.nextPhaseZeroBeat(nextBeat + 1);
  let refusal: { ok: false; message: string } | null = null;
  for (let tries = 0; tries < SWITCH_BOUNDARY_TRIES || startBeat <= lastLanding; tries++) {
    const p = planSwitch({
      basePlan,
      from,
      to,
      startBeat,
      transition: s.transition((startBeat & 1) as 0 | 1),
      slots: s.slots,
      fromBeat: nextBeat,
    });
    const busy = p.ok ? busyHandLanding(p.trial, startBeat, airborne, s.timeOfBeat) : null;
    if (p.ok && busy === null) return { ok: true, startBeat, plan: p };
    refusal ??= p.ok
      ? {
          ok: false,
          message: `the transition from ${from.normalized} to ${to.normalized} would land a ball in a busy hand on beat ${busy}`,
        }
      : p;
    startBeat = basePlan.nextPhaseZeroBeat(startBeat + 1);
  }
  return refusal!;
}
