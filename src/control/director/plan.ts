// The throw plan: which hand throws what on every absolute beat, as a chain of segments (the running
// pattern, transition throws, the next pattern). Pure bookkeeping: no physics, no timing in seconds.
import type { Hand, Pattern } from '../../siteswap/types';

/** What a hand does on a planned beat. */
export type PlannedThrowKind =
  /** A real throw: the ball leaves the hand and lands `value` beats later in `dest`. */
  | 'throw'
  /** A 2 to the same hand: the ball stays in the hand until that hand's next beat. */
  | 'hold'
  /** The ball is put away (removing a ball while juggling; not a drop). */
  | 'store';

export interface PlannedThrow {
  /** Absolute beat (beat 0 is the first throw of the session). */
  beat: number;
  hand: Hand;
  value: number;
  dest: Hand;
  /** Absolute beat at which the ball is thrown again (beat + value). */
  landBeat: number;
  kind: PlannedThrowKind;
  /** Which segment wrote it: the pattern text, or "transition a -> b". */
  label: string;
}

/** A throw within one period of a segment; for async segments hand/dest follow the absolute beat. */
export interface SegmentThrow {
  /** Beat within the segment's period, 0-based. */
  beat: number;
  hand: Hand;
  value: number;
  dest: Hand;
  /** True for a throw that puts the ball away instead of throwing it. */
  store?: boolean;
}

export interface PlanSegment {
  label: string;
  /** First absolute beat of the segment. */
  startBeat: number;
  /** Beats per repetition. */
  period: number;
  /** Number of repetitions; Infinity for the running pattern. */
  repeats: number;
  /**
   * Async: one hand per beat, right on even absolute beats, so hand and dest are recomputed from
   * the absolute beat (an odd-period pattern alternates hands between repetitions).
   * Sync: hands as written; the segment must start on an even absolute beat.
   */
  sync: boolean;
  throws: SegmentThrow[];
  /** The pattern this segment repeats, when it is one. */
  pattern?: Pattern;
}

export function segmentEndBeat(segment: PlanSegment): number {
  return segment.startBeat + segment.period * segment.repeats;
}

/** A segment that repeats `pattern` forever from `startBeat`. */
export function patternSegment(pattern: Pattern, startBeat: number): PlanSegment {
  if (pattern.schedule.sync && startBeat % 2 !== 0)
    throw new RangeError(`a sync pattern must start on an even beat, not ${startBeat}`);
  return {
    label: pattern.normalized || pattern.input,
    startBeat,
    period: pattern.schedule.period,
    repeats: Infinity,
    sync: pattern.schedule.sync,
    throws: pattern.schedule.throws.map((t) => ({
      beat: t.beat,
      hand: t.hand,
      value: t.value,
      dest: t.dest,
    })),
    pattern,
  };
}

/** A finite async segment of single throws, one value per beat (0 = nothing, -0 never used). */
export function asyncValuesSegment(
  label: string,
  startBeat: number,
  values: readonly number[],
  storeBeats: ReadonlySet<number> = new Set(),
): PlanSegment {
  const throws: SegmentThrow[] = [];
  values.forEach((value, i) => {
    const hand = ((startBeat + i) & 1) as Hand;
    if (storeBeats.has(i)) throws.push({ beat: i, hand, value: 0, dest: hand, store: true });
    else if (value > 0)
      throws.push({ beat: i, hand, value, dest: ((startBeat + i + value) & 1) as Hand });
  });
  return { label, startBeat, period: Math.max(1, values.length), repeats: 1, sync: false, throws };
}

/** The chain of segments; the last one repeats forever. */
export class ThrowPlan {
  private readonly segments: PlanSegment[] = [];
  /** throwsAt results by beat (the plan only changes in switchAt, which clears it). */
  private readonly cache = new Map<number, PlannedThrow[]>();
  /** Bumped on every change, so callers can cache what they derive from the plan. */
  version = 0;

  constructor(first: PlanSegment) {
    if (first.repeats !== Infinity) throw new RangeError('the first segment must repeat forever');
    this.segments.push(first);
  }

  /** An independent copy, for dry runs of a switch. */
  clone(): ThrowPlan {
    const copy = new ThrowPlan({ ...this.segments[0], repeats: Infinity });
    copy.segments.length = 0;
    for (const s of this.segments) copy.segments.push({ ...s });
    return copy;
  }

  /** Takes over `other`'s segments (undoing a switch from a clone made before it). */
  restore(other: ThrowPlan): void {
    this.segments.length = 0;
    for (const s of other.segments) this.segments.push({ ...s });
    this.cache.clear();
    this.version++;
  }

  /** The segments in order (read-only view). */
  list(): readonly PlanSegment[] {
    return this.segments;
  }

  /** The segment that owns `beat` (the first one for beats before it starts). */
  segmentAt(beat: number): PlanSegment {
    for (let i = this.segments.length - 1; i >= 0; i--)
      if (beat >= this.segments[i].startBeat) return this.segments[i];
    return this.segments[0];
  }

  /** The running (last, endless) segment. */
  last(): PlanSegment {
    return this.segments[this.segments.length - 1];
  }

  /** Everything planned on `beat`, right hand first (shared arrays: do not modify). */
  throwsAt(beat: number): readonly PlannedThrow[] {
    const hit = this.cache.get(beat);
    if (hit) return hit;
    if (this.cache.size > 512) this.cache.clear();
    const out = this.computeThrowsAt(beat);
    this.cache.set(beat, out);
    return out;
  }

  private computeThrowsAt(beat: number): PlannedThrow[] {
    const seg = this.segmentAt(beat);
    const phase = (((beat - seg.startBeat) % seg.period) + seg.period) % seg.period;
    const out: PlannedThrow[] = [];
    for (const t of seg.throws) {
      if (t.beat !== phase) continue;
      const hand = seg.sync ? t.hand : ((beat & 1) as Hand);
      const dest = seg.sync ? t.dest : (((beat + t.value) & 1) as Hand);
      const kind: PlannedThrowKind = t.store
        ? 'store'
        : t.value === 2 && dest === hand
          ? 'hold'
          : 'throw';
      out.push({
        beat,
        hand,
        value: t.value,
        dest,
        landBeat: beat + t.value,
        kind,
        label: seg.label,
      });
    }
    out.sort((a, b) => a.hand - b.hand);
    return out;
  }

  /** The planned entry of `hand` on `beat`, if any. */
  entryFor(beat: number, hand: Hand): PlannedThrow | undefined {
    return this.throwsAt(beat).find((t) => t.hand === hand);
  }

  /**
   * First beat >= `notBefore` where the running segment is at phase 0 (so the state there is the
   * running pattern's state as written) and, if `evenBeat`, the beat is even.
   */
  nextPhaseZeroBeat(notBefore: number, evenBeat = false): number {
    const seg = this.last();
    let b = notBefore <= seg.startBeat ? seg.startBeat : notBefore;
    const phase = (b - seg.startBeat) % seg.period;
    if (phase !== 0) b += seg.period - phase;
    if (evenBeat && b % 2 !== 0) {
      // An odd period flips parity each repetition; an even one never reaches an even beat.
      if (seg.period % 2 === 0) return Number.NaN;
      b += seg.period;
    }
    return b;
  }

  /** Cuts the running segment at `beat` and appends the given segments (the last must be endless). */
  switchAt(beat: number, next: PlanSegment[]): void {
    const run = this.last();
    if (beat < run.startBeat) throw new RangeError(`cannot switch at beat ${beat} in the past`);
    if ((beat - run.startBeat) % run.period !== 0)
      throw new RangeError(`switch at beat ${beat} is not at a period boundary of ${run.label}`);
    if (next.length === 0 || next[next.length - 1].repeats !== Infinity)
      throw new RangeError('the last appended segment must repeat forever');
    this.cache.clear();
    this.version++;
    run.repeats = (beat - run.startBeat) / run.period;
    if (run.repeats === 0) this.segments.pop();
    let at = beat;
    for (const seg of next) {
      if (seg.startBeat !== at)
        throw new RangeError(`segment ${seg.label} starts at ${seg.startBeat}, expected ${at}`);
      this.segments.push(seg);
      at = segmentEndBeat(seg);
    }
    if (this.segments.length === 0) throw new RangeError('plan lost its segments');
  }
}

/** A ball in the bookkeeping sense: which hand it goes to and the beat it is next thrown on. */
export interface BallSlot {
  hand: Hand;
  beat: number;
}

export interface PlanCheckProblem {
  beat: number;
  hand: Hand;
  message: string;
}

/**
 * Runs the plan forward from `fromBeat` to `toBeat` (exclusive) over the given ball slots and returns
 * the slots left at `toBeat` plus the problems found: a throw with no ball to throw, two balls due
 * in one hand on one beat (this body holds one ball at a time), a ball arriving where nothing is
 * planned.
 */
export function runPlan(
  plan: ThrowPlan,
  slots: readonly BallSlot[],
  fromBeat: number,
  toBeat: number,
): { slots: BallSlot[]; problems: PlanCheckProblem[] } {
  let live = slots.map((s) => ({ ...s }));
  const problems: PlanCheckProblem[] = [];
  // A hand holding a ball through a beat (a 2 to itself) has no room for another on that beat.
  const holdingThrough: [number, number] = [Number.NaN, Number.NaN];
  for (let b = fromBeat; b < toBeat; b++) {
    const planned = plan.throwsAt(b);
    const next: BallSlot[] = [];
    for (const hand of [0, 1] as Hand[]) {
      const due = live.filter((s) => s.beat === b && s.hand === hand);
      const entry = planned.find((t) => t.hand === hand);
      if (due.length > 1)
        problems.push({ beat: b, hand, message: `${due.length} balls due in one hand at once` });
      if (holdingThrough[hand] === b && due.length > 0)
        problems.push({ beat: b, hand, message: 'a ball arrives in a hand that holds another' });
      if (entry?.kind === 'hold' && due.length > 0) holdingThrough[hand] = b + 1;
      if (entry && due.length === 0)
        problems.push({
          beat: b,
          hand,
          message: `a ${entry.value} is planned but no ball is there`,
        });
      if (!entry && due.length > 0)
        problems.push({ beat: b, hand, message: 'a ball arrives but nothing is planned' });
      if (entry && due.length > 0 && entry.kind !== 'store')
        next.push({ hand: entry.dest, beat: entry.landBeat });
    }
    live = live.filter((s) => s.beat !== b).concat(next);
  }
  return { slots: live, problems };
}

/** The state bits from `beat` on: bits[i] = number of balls due at beat + i (per hand pair). */
export function slotsToState(slots: readonly BallSlot[], beat: number): number[] {
  const bits: number[] = [];
  for (const s of slots) {
    const i = s.beat - beat;
    if (i < 0) continue;
    while (bits.length <= i) bits.push(0);
    bits[i]++;
  }
  return bits;
}
