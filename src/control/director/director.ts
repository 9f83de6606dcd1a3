// The director: the thesis's juggling sequence (§3.1) over a two-arm world. It keeps the beat clock
// and the throw plan, switches each hand between catch mode (empty) and throw mode (holding), asks
// the two policies for actions in one batch per role, releases on the beat, and keeps the books
// (throws, catches, drops with their diagnosis). Implements JugglerSession.
import type { Hand, Pattern } from '../../siteswap/types';
import type { SceneSnapshot } from '../../sim/snapshot';
import type { Policy } from '../policy';
import type { JugglerSession, SessionEvent, SessionStats } from '../session';
import { BallsInPlay, type BallBook, type PendingFeed } from './balls';
import { DirectorBooks } from './books';
import { createBeatClock, stepsUntil, type BeatClock } from './clock';
import { clearHandState, createHandStates, type LateThrow } from './handState';
import type { DirectorNotation } from './notation';
import { patternSegment, ThrowPlan, type PlannedThrow } from './plan';
import {
  airborneBalls,
  ballSlots,
  findSwitch,
  replaceableSwitch,
  type FoundSwitch,
  type PendingSwitch,
} from './switch';
import { startupPlan, type FedBall } from './startup';
import {
  ballisticPositionM,
  ballisticVelocityMps,
  BODY_REACH_MPS,
  throwVelocityMps,
} from './targets';
import type { DirectorWorld } from './world';
import type { ExecutionNoise } from '../executionNoise';
import { handoverDistance, handoverStateOfObservation } from '../../env/handover';
import { defaultTaskDistribution, longestThrowTimeLeftS } from '../../env/tasks';
import { unsupportedReason } from '../verdict';
import { diagnoseDrop, handName, type DropDiagnosis, type ThrowRecord } from '../verdictDiagnosis';

export type { DirectorNotation } from './notation';

/** A late catch still gets this much time in the hand before its throw, s. */
export const LATE_MIN_DWELL_S = 0.06;
/** A throw waits at most this long after its beat for a late ball, s. */
export const LATE_GRACE_S = 0.15;
/**
 * A 1 leaves this much before its beat, s: it lands that much earlier too, so the hand it goes to
 * has more than the thesis's bare 0.1 s (at 0.5 s hand period) to turn it into its next throw.
 */
export const ONE_EARLY_S = 0.08;
/** A 1 leaves early only if its ball has been in the hand at least this long by then, s. */
const MIN_HOLD_BEFORE_EARLY_S = 0.12;
/** A ball due in a hand that has just thrown arrives this long after that release, s. */
const BUSY_HAND_MARGIN_S = 0.1;
/** ...and at least this long before its own throw, s. */
const MIN_DWELL_S = 0.08;
/** A late throw's flight is shortened to land on time, but never below this fraction of nominal. */
const LATE_MIN_FLIGHT_FRACTION = 0.6;
/**
 * The most balls siteswap can take a juggler to one at a time: going from 32 to 33 balls needs a
 * throw of 33, the one value with no character (its letter is the cross mark x).
 */
export const NOTATION_MAX_BALLS = 32;

export interface DirectorConfig {
  world: DirectorWorld;
  pattern: Pattern;
  policies: { catch: Policy; throw: Policy };
  notation: DirectorNotation;
  handPeriodS: number;
  windMps2: number;
  /** Correct throws for the wind's drift (default true). */
  aimIntoWind?: boolean;
  /** How early a 1 leaves before its beat, s (default ONE_EARLY_S). */
  oneEarlyS?: number;
  /** Aim 1s at the destination hand's throw point rather than its catch point (default false). */
  handAcrossOnes?: boolean;
  /** Keep at most this many events between drains (the CLI drains rarely). */
  maxQueuedEvents?: number;
  /** Fastest release the body makes, m/s, which caps addBall (default BODY_REACH_MPS). */
  reachMps?: number;
  /** Execution noise at the release (executionNoise.ts); none when absent or null. */
  noise?: ExecutionNoise | null;
}

/**
 * What a fresh start says of the balls the plan lost: "2 balls were dropped, so the juggler picks
 * them up and starts" (then the pattern and "afresh"), with those missed (still falling) counted.
 */
function lostBallsWords(dropped: number, missed: number): string {
  const balls = (n: number) => (n === 1 ? '1 ball' : `${n} balls`);
  const lost = dropped + missed;
  const what =
    dropped === 0
      ? `${balls(missed)} ${missed === 1 ? 'was' : 'were'} missed`
      : missed === 0
        ? `${balls(dropped)} ${dropped === 1 ? 'was' : 'were'} dropped`
        : `${balls(dropped)} ${dropped === 1 ? 'was' : 'were'} dropped and ${missed} missed`;
  return `${what}, so the juggler picks ${lost === 1 ? 'it' : 'them'} up and starts`;
}

/** Both hands, right first: the order in which every phase of a step visits them. */
const HANDS: readonly Hand[] = [0, 1];

/**
 * The throw env's default tasks: the starts the handover distance is measured against, and the
 * longest time before a release the throw is handed (the hand holds the ball until then).
 */
const THROW_TASK = defaultTaskDistribution();

export class Director implements JugglerSession {
  private readonly world: DirectorWorld;
  private readonly policies: { catch: Policy; throw: Policy };
  private readonly notation: DirectorNotation;
  /** Beats <-> seconds; beat 0 one dwell after the start. */
  readonly clock: BeatClock;
  private readonly plan: ThrowPlan;
  private readonly maxQueuedEvents: number;
  private pattern: Pattern;
  private windMps2: number;
  private readonly aimIntoWind: boolean;
  private readonly oneEarlyS: number;
  private readonly handAcrossOnes: boolean;
  private readonly reachMps: number;
  private readonly handPeriodS: number;
  private readonly noise: ExecutionNoise | null;
  /** The longest time before a release the throw policy is handed, s (THROW_TASK). */
  private readonly throwWindowS: number;
  /** The next beat whose throws have not been executed. */
  private nextBeat = 0;
  /** The highest throw the plan has held, which bounds its look-aheads. */
  private maxThrow: number;
  private readonly balls = new BallsInPlay();
  private readonly hands = createHandStates();
  private readonly books = new DirectorBooks();
  private events: SessionEvent[] = [];
  private fault: string | null = null;
  private pendingSwitch: PendingSwitch | null = null;
  /** Balls that fell since the juggle (re)started: a switch they spoil restarts the juggle. */
  private dropsSinceStart = 0;
  /** This step's observations and the hands they belong to, one batch per role. */
  private readonly catchObs: Float32Array;
  private readonly throwObs: Float32Array;
  private readonly catchArms: Hand[] = [];
  private readonly throwArms: Hand[] = [];

  constructor(config: DirectorConfig) {
    this.world = config.world;
    this.policies = config.policies;
    this.notation = config.notation;
    this.pattern = config.pattern;
    this.windMps2 = config.windMps2;
    this.aimIntoWind = config.aimIntoWind ?? true;
    this.oneEarlyS = config.oneEarlyS ?? ONE_EARLY_S;
    this.handAcrossOnes = config.handAcrossOnes ?? false;
    this.maxQueuedEvents = config.maxQueuedEvents ?? 10_000;
    this.reachMps = config.reachMps ?? BODY_REACH_MPS;
    this.handPeriodS = config.handPeriodS;
    this.noise = config.noise ?? null;
    this.throwWindowS = longestThrowTimeLeftS(THROW_TASK, this.world.dtS);
    const why = unsupportedReason(config.pattern);
    if (why) throw new RangeError(why);
    this.catchObs = new Float32Array(2 * this.world.catchObsSize);
    this.throwObs = new Float32Array(2 * this.world.throwObsSize);
    this.maxThrow = config.pattern.maxThrow;
    this.plan = new ThrowPlan(patternSegment(config.pattern, 0));
    // Beat 0 comes one dwell after t = 0, so the first throws have their usual time to prepare.
    const leadS = this.notation.timing(3).dwellS;
    this.clock = createBeatClock(config.handPeriodS, this.world.timeS + leadS);
    this.world.setWind(this.windMps2);
    this.startBalls();
  }

  /**
   * Balls in the hands and fed in along the pattern's own virtual past throws (startup.ts), for a
   * pattern that starts on `atBeat` of `plan` (the plan itself at the start).
   */
  private startBalls(plan: ThrowPlan = this.plan, atBeat = 0): void {
    const start = startupPlan(plan, this.maxThrow + 2, atBeat);
    for (const h of start.held) {
      const id = this.world.addBallInHand(h.hand);
      this.hands[h.hand].heldSinceS = -Infinity;
      this.balls.add({ id, status: 'held', hand: h.hand, dueBeat: h.beat, catchTimeS: 0 });
    }
    for (const f of start.fed) this.queueFeed(f);
  }

  /** Schedules a ball to enter along the virtual throw `f` (clipped to start no earlier than now). */
  private queueFeed(f: FedBall): PendingFeed {
    const releaseS = this.clock.timeOfBeat(f.beat);
    const flightTimeS = this.flightS(f, this.clock.timeOfBeat(f.beat));
    const releaseM = this.world.throwPointM(f.hand);
    const catchPointM = this.world.catchPointM(f.dest);
    const g = this.world.gravityMps2;
    // A fed ball is nobody's throw: it always arrives as planned, whatever the juggler aims.
    const v0 = throwVelocityMps(releaseM, catchPointM, flightTimeS, g, this.windMps2);
    const now = this.world.timeS;
    const spawnS = Math.max(now, releaseS);
    const dt = spawnS - releaseS;
    const record: ThrowRecord = {
      ball: -1,
      beat: f.beat,
      hand: f.hand,
      value: f.value,
      dest: f.dest,
      releaseTimeS: releaseS,
      releaseM,
      wantedMps: v0,
      achievedMps: v0,
      plannedFlightS: flightTimeS,
      catchPointM,
      fed: true,
    };
    const feed: PendingFeed = {
      spawnTimeS: spawnS,
      positionM: ballisticPositionM(releaseM, v0, dt, this.windMps2, g),
      velocityMps: ballisticVelocityMps(v0, dt, this.windMps2, g),
      record,
    };
    this.balls.queueFeed(feed);
    return feed;
  }

  private emit(e: SessionEvent): void {
    if (this.events.length >= this.maxQueuedEvents) this.events.shift();
    this.events.push(e);
  }

  /**
   * One 10 ms control step, phase by phase: fed balls enter, the releases due on this step leave
   * (early, on the beat, deferred by the timing noise, after a late catch), each hand takes its
   * mode, the policies act, the world steps and its catches and drops go into the books.
   */
  async step(): Promise<void> {
    if (this.fault) return;
    const now = this.world.timeS;
    this.enterFedBalls();
    this.releaseEarlyThrows(now);
    this.executeDueBeats(now);
    this.releaseDeferredThrows(now);
    this.releaseLateThrows(now);
    this.chooseModes(now);
    await this.queryPolicies();
    this.world.step();
    this.handleWorldEvents();
  }

  /** Fed balls whose time has come enter the scene mid-flight. */
  private enterFedBalls(): void {
    const now = this.world.timeS;
    for (let f = this.balls.takeDueFeed(now); f; f = this.balls.takeDueFeed(now)) {
      const id = this.world.addBallInFlight(f.positionM, f.velocityMps);
      f.record.ball = id;
      this.balls.add({
        id,
        status: 'air',
        hand: f.record.dest,
        dueBeat: f.record.beat + f.record.value,
        catchTimeS: f.record.releaseTimeS + f.record.plannedFlightS,
        last: f.record,
      });
    }
  }

  /**
   * Early 1s (and throws the timing noise makes early) leave before their beat, on the step
   * nearest their release; everything else at the control step nearest its beat.
   */
  private releaseEarlyThrows(now: number): void {
    for (const hand of HANDS) {
      const h = this.hands[hand];
      if (h.late || h.deferred || this.world.heldBall(hand) === null) continue;
      const e = this.nextEntryFor(hand, this.nextBeat);
      if (
        e &&
        e.kind === 'throw' &&
        (e.value === 1 || this.releaseTimeS(e) < this.clock.timeOfBeat(e.beat)) &&
        stepsUntil(this.releaseTimeS(e), now, this.world.dtS) === 0
      ) {
        this.releaseAs(hand, e, this.flightS(e, this.releaseTimeS(e)));
        h.releasedEarly.add(e.beat);
      }
    }
  }

  /** Every beat due on this step: its throws, holds and stores (release happens between steps). */
  private executeDueBeats(now: number): void {
    while (stepsUntil(this.clock.timeOfBeat(this.nextBeat), now, this.world.dtS) === 0)
      this.executeBeat(this.nextBeat++);
  }

  /** Throws the timing noise made late leave on the step nearest their noisy release. */
  private releaseDeferredThrows(now: number): void {
    for (const hand of HANDS) {
      const h = this.hands[hand];
      const d = h.deferred;
      if (!d || stepsUntil(this.releaseTimeS(d), now, this.world.dtS) > 0) continue;
      h.deferred = null;
      if (this.world.heldBall(hand) !== null) this.releaseAs(hand, d, this.flightS(d, now));
    }
  }

  /** A late catch's throw leaves after the ball's short dwell; a ball never caught is given up. */
  private releaseLateThrows(now: number): void {
    for (const hand of HANDS) {
      const h = this.hands[hand];
      const l = h.late;
      if (!l) continue;
      if (l.releaseS === null && now > l.giveUpS) h.late = null;
      else if (l.releaseS !== null && stepsUntil(l.releaseS, now, this.world.dtS) === 0) {
        this.releaseAs(hand, l.entry, this.lateFlightS(l, now));
        h.late = null;
      }
    }
  }

  /**
   * Modes: holding -> throw mode toward the next planned throw; empty -> catch mode. Fills this
   * step's observation batches (catchArms, throwArms).
   */
  private chooseModes(now: number): void {
    this.catchArms.length = 0;
    this.throwArms.length = 0;
    for (const hand of HANDS) {
      const h = this.hands[hand];
      const throwing = h.wasThrowing;
      h.wasThrowing = false;
      const held = this.world.heldBall(hand);
      // An empty hand always catches (the world never lets a hand re-catch the ball it released
      // before that ball has left its catch radius).
      this.world.setCatching(hand, held === null);
      if (held === null) this.prepareCatch(hand);
      else this.prepareThrow(hand, held, throwing, now);
    }
  }

  /** An empty hand tracks the ball due to it soonest, or holds its ready pose. */
  private prepareCatch(hand: Hand): void {
    const incoming = this.balls.incomingFor(hand);
    if (!incoming) {
      this.world.holdReady(hand);
      return;
    }
    this.world.buildCatchObservation(
      hand,
      incoming.id,
      this.catchObs.subarray(this.catchArms.length * this.world.catchObsSize),
    );
    this.catchArms.push(hand);
  }

  /**
   * A holding hand works toward its next throw once that is within the throw window; until then,
   * or with nothing to throw, or a ball to put away, it waits in its ready pose.
   */
  private prepareThrow(hand: Hand, held: number, wasThrowing: boolean, now: number): void {
    const world = this.world;
    const h = this.hands[hand];
    const l = h.late;
    const e = l ? l.entry : (h.deferred ?? this.nextEntryFor(hand, this.nextBeat));
    if (!e) {
      world.holdReady(hand);
      return;
    }
    if (e.kind === 'store') {
      // Put away on its beat (executeBeat); until then the hand waits with it.
      world.holdReady(hand);
      return;
    }
    const releaseS = l ? (l.releaseS ?? now) : this.releaseTimeS(e);
    // Whole control steps, as the envs give it: the steps until the release (stepsUntil).
    const leftS = stepsUntil(releaseS, now, world.dtS) * world.dtS;
    if (leftS > this.throwWindowS + 1e-9) {
      // A long dwell (a slow tempo): the hand waits with the ball until the throw's window.
      world.holdReady(hand);
      return;
    }
    const flightS = l ? this.lateFlightS(l, releaseS) : this.flightS(e, releaseS);
    const obs = this.throwObs.subarray(this.throwArms.length * world.throwObsSize);
    world.buildThrowObservation(hand, held, leftS, this.wantedVelocity(e, flightS), obs);
    this.throwArms.push(hand);
    h.wasThrowing = true;
    if (!wasThrowing)
      this.books.recordHandover(handoverDistance(handoverStateOfObservation(obs), THROW_TASK));
  }

  /**
   * The catch batch, then the throw batch, each to its policy; the actions go to the arms. One
   * query after the other: onnxruntime-web runs one wasm session at a time anyway, and a sweep of
   * hundreds of thousands of interleaved runs of two sessions once aborted in the wasm.
   */
  private async queryPolicies(): Promise<void> {
    await this.actRole('catch');
    await this.actRole('throw');
  }

  private async actRole(role: 'catch' | 'throw'): Promise<void> {
    const arms = role === 'catch' ? this.catchArms : this.throwArms;
    if (arms.length === 0) return;
    const policy = this.policies[role];
    const obsSize = role === 'catch' ? this.world.catchObsSize : this.world.throwObsSize;
    const obs = (role === 'catch' ? this.catchObs : this.throwObs).subarray(
      0,
      arms.length * obsSize,
    );
    const actions = await policy.act(obs, arms.length);
    const n = policy.actionSize;
    arms.forEach((arm, i) => this.world.applyAction(arm, actions.subarray(i * n, (i + 1) * n)));
  }

  /** The world's catches, drops and faults of the step just taken, into the books and events. */
  private handleWorldEvents(): void {
    for (const ev of this.world.drainEvents()) {
      if (ev.kind === 'nan') {
        this.fault = ev.message;
        this.emit({ timeS: ev.timeS, kind: 'error', message: `simulation fault: ${ev.message}` });
        continue;
      }
      const ball = ev.ball ?? -1;
      const book = this.balls.get(ball);
      if (ev.kind === 'catch' && ev.arm !== undefined) {
        const hand = ev.arm;
        const h = this.hands[hand];
        this.books.recordCatch(Math.abs(ev.y - this.world.catchPointM(hand)[1]));
        if (book) {
          book.status = 'held';
          book.hand = hand;
        }
        h.heldSinceS = ev.timeS;
        this.emit({
          timeS: ev.timeS,
          kind: 'catch',
          hand,
          ball,
          message: `${handName(hand)} hand catches ball ${ball}`,
        });
        const l = h.late;
        if (l && l.releaseS === null) l.releaseS = ev.timeS + LATE_MIN_DWELL_S;
        if (h.storeOnCatch) {
          h.storeOnCatch = false;
          this.storeHeld(hand);
        }
      } else if (ev.kind === 'drop') {
        if (book) book.status = 'dropped';
        this.dropsSinceStart++;
        const diagnosis = diagnoseDrop(
          ball,
          ev.timeS,
          book?.last,
          this.windMps2,
          this.world.gravityMps2,
        );
        this.books.recordDrop(ev.timeS, diagnosis);
        this.emit({ timeS: ev.timeS, kind: 'drop', ball, message: `drop ${diagnosis.message}` });
      }
    }
  }

  /** The first real throw (or store) planned for `hand` from `fromBeat` on, skipping holds. */
  private nextEntryFor(hand: Hand, fromBeat: number): PlannedThrow | null {
    const e = this.cachedNextEntryFor(hand, fromBeat);
    // A 1 already released ahead of its beat is done: the ball now held is for the next one.
    if (e && this.hands[hand].releasedEarly.has(e.beat))
      return this.searchNextEntry(hand, e.beat + 1);
    return e;
  }

  private cachedNextEntryFor(hand: Hand, fromBeat: number): PlannedThrow | null {
    const h = this.hands[hand];
    const c = h.nextEntry;
    if (
      c &&
      c.version === this.plan.version &&
      c.fromBeat <= fromBeat &&
      (c.entry === null || c.entry.beat >= fromBeat)
    )
      return c.entry;
    const entry = this.searchNextEntry(hand, fromBeat);
    h.nextEntry = { version: this.plan.version, fromBeat, entry };
    return entry;
  }

  private searchNextEntry(hand: Hand, fromBeat: number): PlannedThrow | null {
    const horizon = fromBeat + 2 * this.maxThrow + 2 * this.plan.last().period + 4;
    for (let b = fromBeat; b < horizon; b++) {
      const e = this.plan.entryFor(b, hand);
      if (e && e.kind !== 'hold') return e;
    }
    return null;
  }

  /**
   * Where a throw is aimed: the destination hand's catch point, except that a 1 (a quick pass,
   * thrown again on the next beat) is handed across to where that hand throws from, so the short
   * dwell it leaves is not spent travelling.
   */
  private aimPointM(e: { value: number; dest: Hand }): [number, number] {
    return e.value === 1 && this.handAcrossOnes
      ? this.world.throwPointM(e.dest)
      : this.world.catchPointM(e.dest);
  }

  private wantedVelocity(e: PlannedThrow, flightTimeS: number): [number, number] {
    return this.aimedVelocity(e, this.world.throwPointM(e.hand), flightTimeS);
  }

  /** The release velocity that lands throw `e` on its aim point `flightTimeS` after `fromM`. */
  private aimedVelocity(
    e: PlannedThrow,
    fromM: readonly [number, number],
    flightTimeS: number,
  ): [number, number] {
    return throwVelocityMps(
      fromM,
      this.aimPointM(e),
      flightTimeS,
      this.world.gravityMps2,
      // The juggler feels the wind and aims into it (the catch policy absorbs what is left).
      this.aimIntoWind ? this.windMps2 : 0,
    );
  }

  /** Releases the ball `hand` holds as the planned throw `e`, `flightTimeS` long. */
  private releaseAs(hand: Hand, e: PlannedThrow, flightTimeS: number): void {
    const wanted = this.wantedVelocity(e, flightTimeS);
    const r = this.world.release(hand);
    if (!r) return;
    if (this.noise) {
      // The hand's release, as executed: speed and direction off by the execution noise.
      r.velocityMps = this.noise.releaseVelocity(r.velocityMps, e.beat, hand);
      this.world.setBallVelocity(r.ball, r.velocityMps);
    }
    this.hands[hand].heldSinceS = null;
    const now = this.world.timeS;
    const record: ThrowRecord = {
      ball: r.ball,
      beat: e.beat,
      hand,
      value: e.value,
      dest: e.dest,
      releaseTimeS: now,
      releaseM: r.positionM,
      wantedMps: wanted,
      achievedMps: r.velocityMps,
      plannedFlightS: flightTimeS,
      catchPointM: this.aimPointM(e),
      fed: false,
    };
    const book = this.balls.get(r.ball);
    if (book) {
      book.status = 'air';
      book.hand = e.dest;
      book.dueBeat = e.landBeat;
      book.catchTimeS = now + flightTimeS;
      book.last = record;
    }
    const aim = this.aimedVelocity(e, r.positionM, flightTimeS);
    this.books.recordThrow(r.velocityMps, wanted, aim);
    this.emit({
      timeS: now,
      kind: 'throw',
      hand,
      ball: r.ball,
      value: e.value,
      wanted,
      achieved: r.velocityMps,
      message: `${handName(hand)} hand throws a ${e.value} to the ${handName(e.dest)} hand (beat ${e.beat})`,
    });
  }

  private storeHeld(hand: Hand): void {
    const id = this.world.heldBall(hand);
    if (id === null) return;
    this.world.storeBall(id);
    this.hands[hand].heldSinceS = null;
    const book = this.balls.get(id);
    if (book) book.status = 'stored';
    this.emit({
      timeS: this.world.timeS,
      kind: 'ball-removed',
      hand,
      ball: id,
      message: `${handName(hand)} hand puts ball ${id} away`,
    });
  }

  /** When a planned throw leaves the hand, s: as planned, off by the timing noise if any. */
  private releaseTimeS(e: PlannedThrow): number {
    const planned = this.plannedReleaseTimeS(e);
    if (!this.noise || e.kind !== 'throw') return planned;
    return planned + this.noise.releaseOffsetS(e.beat, e.hand);
  }

  /** When a planned throw is meant to leave the hand, s (on its beat; a 1 early). */
  private plannedReleaseTimeS(e: PlannedThrow): number {
    const onBeatS = this.clock.timeOfBeat(e.beat);
    if (e.value !== 1 || e.kind !== 'throw') return onBeatS;
    // Early only if the ball will have been in the hand long enough by then (a ball fed in just
    // after the hand's previous throw, as in "(3x,+1)!", leaves on the beat).
    const since = this.hands[e.hand].heldSinceS;
    if (since !== null && onBeatS - this.oneEarlyS - since < MIN_HOLD_BEFORE_EARLY_S)
      return onBeatS;
    return onBeatS - this.oneEarlyS;
  }

  /** Executes the plan for `beat`: throws, holds and stores of both hands. */
  private executeBeat(beat: number): void {
    for (const e of this.plan.throwsAt(beat)) {
      const hand = e.hand;
      const h = this.hands[hand];
      if (h.releasedEarly.delete(beat)) continue;
      const held = this.world.heldBall(hand);
      if (e.kind === 'hold') {
        const book = held === null ? null : this.balls.get(held);
        if (book) book.dueBeat = e.landBeat;
        continue;
      }
      // An empty hand whose ball for this beat is still in the air: a late catch.
      const lateBall = held === null ? this.balls.incomingFor(hand) : null;
      const isLate = lateBall !== null && lateBall.dueBeat === beat;
      if (e.kind === 'store') {
        if (held !== null) this.storeHeld(hand);
        else if (isLate) h.storeOnCatch = true;
        continue;
      }
      if (held !== null) {
        // A release the timing noise puts after this step waits for its own step.
        if (this.noise && stepsUntil(this.releaseTimeS(e), this.world.timeS, this.world.dtS) > 0)
          h.deferred = e;
        else this.releaseAs(hand, e, this.flightS(e, this.world.timeS));
      } else if (isLate) {
        // A late catch: throw as soon as it is caught, aiming to land on time (thesis §3.1).
        h.late = { entry: e, giveUpS: this.world.timeS + LATE_GRACE_S, releaseS: null };
      }
    }
  }

  /**
   * Flight time of a planned throw released at `releaseS`: the thesis's eq. 2.1, except when the
   * destination hand also throws on the beat before the landing one (a sync pair followed by
   * `!`, mixed transitions): then the ball comes down after that release, not during it (a hand
   * holds one ball), leaving a shorter dwell.
   */
  private flightS(
    e: { beat: number; value: number; dest: Hand; landBeat: number },
    releaseS: number,
  ): number {
    const nominal = this.notation.timing(e.value).flightTimeS;
    const before = this.plan.entryFor(e.landBeat - 1, e.dest);
    if (!before || before.kind === 'hold' || e.landBeat - 1 <= e.beat) return nominal;
    const landS = this.clock.timeOfBeat(e.landBeat);
    const earliestCatchS = this.releaseTimeS(before) + BUSY_HAND_MARGIN_S;
    const t = Math.max(nominal, earliestCatchS - releaseS);
    return Math.min(t, landS - releaseS - MIN_DWELL_S);
  }

  private lateFlightS(l: LateThrow, releaseS: number): number {
    const nominal = this.notation.timing(l.entry.value).flightTimeS;
    const onTime = this.clock.timeOfBeat(l.entry.beat) + nominal - releaseS;
    return Math.max(onTime, LATE_MIN_FLIGHT_FRACTION * nominal);
  }

  /** The scene now; the same object (its typed arrays refilled) on every call: copy to keep one. */
  snapshot(): SceneSnapshot {
    return this.world.snapshot();
  }

  stats(): SessionStats {
    return this.books.stats(this.world.timeS);
  }

  /** The first drop's diagnosis (null while none). */
  firstDropDiagnosis(): DropDiagnosis | null {
    return this.books.firstDropDiagnosis();
  }

  /** A simulation fault (NaN, blow-up) that stopped the session, or null. */
  faultMessage(): string | null {
    return this.fault;
  }

  /** The pattern now running (the target of the last switch once it has begun). */
  currentPattern(): Pattern {
    return this.pattern;
  }

  /** Balls on stage: held or in the air (not those still waiting to be fed in). */
  liveBalls(): number {
    return this.balls.liveCount();
  }

  drainEvents(): SessionEvent[] {
    const out = this.events;
    this.events = [];
    return out;
  }

  setWind(windMps2: number): void {
    this.windMps2 = windMps2;
    this.world.setWind(windMps2);
  }

  /**
   * The throw an executed beat still owes ball `b`: the deferred release of the ball its hand
   * holds, or the late catch's throw for the ball coming down into an empty hand. Null if none.
   */
  private owedThrow(b: BallBook): PlannedThrow | null {
    if (b.status === 'held') {
      const d = this.hands[b.hand].deferred;
      return d && this.world.heldBall(b.hand) === b.id ? d : null;
    }
    const l = b.status === 'air' ? this.hands[b.hand].late : null;
    return l && l.entry.beat === b.dueBeat && this.balls.incomingFor(b.hand) === b ? l.entry : null;
  }

  /** When the ball of an owed (deferred) throw comes down, s: its noisy release plus its flight. */
  private owedCatchTimeS(d: PlannedThrow): number {
    const releaseS = this.releaseTimeS(d);
    return releaseS + this.flightS(d, releaseS);
  }

  /** Undoes a pending switch: its plan, its pattern, its new balls (taken back by the helper). */
  private undoPending(p: PendingSwitch): void {
    this.plan.restore(p.planBefore);
    this.pattern = p.patternBefore;
    for (const f of p.feeds) {
      if (this.balls.cancelFeed(f)) continue;
      const book = this.balls.get(f.record.ball);
      if (!book || book.status !== 'air') continue;
      this.world.storeBall(book.id);
      book.status = 'stored';
      this.emit({
        timeS: this.world.timeS,
        kind: 'ball-removed',
        ball: book.id,
        message: `ball ${book.id}, tossed in for a switch that was replaced, is taken back`,
      });
    }
    this.pendingSwitch = null;
  }

  /**
   * Switches to `to` at the next period boundary of the running pattern (leaving the next beat
   * alone, its throw is being prepared) where it fits (switch.ts), with the library's transition
   * throws; a changed ball count feeds new balls into the free slots or puts balls away.
   */
  private switchTo(to: Pattern, label: string): { ok: true } | { ok: false; message: string } {
    const why = unsupportedReason(to);
    if (why) return { ok: false, message: why };
    // A switch not begun yet is replaced: plan from where the juggle stood before it.
    const pending = replaceableSwitch(this.pendingSwitch, this.nextBeat, this.balls);
    const basePlan = pending ? pending.planBefore : this.plan;
    const from = basePlan.last().pattern ?? (pending ? pending.patternBefore : this.pattern);
    const owed = (b: BallBook) => this.owedThrow(b);
    const slots = ballSlots(this.balls, this.nextBeat, owed, pending?.feeds);
    const found = findSwitch({
      basePlan,
      from,
      to,
      nextBeat: this.nextBeat,
      slots,
      airborne: airborneBalls(this.balls, owed, (d) => this.owedCatchTimeS(d), pending?.feeds),
      transition: (startParity) => this.notation.transition(from, to, startParity),
      timeOfBeat: (b) => this.clock.timeOfBeat(b),
    });
    if (!found.ok) {
      // Balls the plan has lost (dropped, or missed and past their beat): start afresh instead.
      const missed = slots.filter((b) => b.beat < this.nextBeat).length;
      if (this.dropsSinceStart + missed === 0) return found;
      return this.restartInto(to, label, missed);
    }
    if (pending) this.undoPending(pending);
    this.commitSwitch(found, from, to, label);
    return { ok: true };
  }

  /** Puts a found switch into the plan, tosses in the balls it adds and announces it. */
  private commitSwitch(
    found: Extract<FoundSwitch, { ok: true }>,
    from: Pattern,
    to: Pattern,
    label: string,
  ): void {
    const { startBeat, plan: planned } = found;
    const planBefore = this.plan.clone();
    const patternBefore = this.pattern;
    this.plan.switchAt(startBeat, planned.segments);
    this.maxThrow = Math.max(this.maxThrow, to.maxThrow, ...planned.throwValues);
    this.pattern = to;
    const feeds: PendingFeed[] = [];
    for (const s of planned.added) {
      // A helper tosses the new ball into the free slot, as a throw of the new pattern's height.
      const value = Math.max(3, to.balls);
      const beat = s.beat - value;
      const hand = (value % 2 === 0 ? s.hand : 1 - s.hand) as Hand;
      feeds.push(this.queueFeed({ beat, hand, value, dest: s.hand, landBeat: s.beat }));
      this.emit({
        timeS: this.world.timeS,
        kind: 'ball-added',
        hand: s.hand,
        message: `a new ball is tossed to the ${handName(s.hand)} hand for beat ${s.beat}`,
      });
    }
    this.pendingSwitch = { startBeat, planBefore, patternBefore, feeds };
    this.emit({
      timeS: this.world.timeS,
      kind: 'pattern',
      message: `${label}: ${from.normalized} -> ${to.normalized} at beat ${startBeat}${
        planned.beats > 0 ? ` (${planned.text})` : ''
      }`,
    });
  }

  /**
   * A fresh start on `to` after drops spoiled the plan (no transition fits the balls left; `missed`
   * more are still up but past the beat they were due on): the juggler puts away the balls in its
   * hands and in the air, picks up those on the floor, and starts `to` as at the beginning
   * (startup.ts), its first beat one dwell from now. The beat clock, the books and the wind go on.
   */
  private restartInto(to: Pattern, label: string, missed: number): { ok: true } {
    const why = lostBallsWords(this.dropsSinceStart, missed);
    for (const b of this.balls.all()) {
      if (b.status === 'stored' || b.status === 'pending') continue;
      this.world.storeBall(b.id);
      b.status = 'stored';
    }
    this.balls.clearFeeds();
    for (const h of this.hands) clearHandState(h);
    this.pendingSwitch = null;
    this.dropsSinceStart = 0;
    // The first beat at least one dwell (as at the start) from now; even for a sync pattern.
    const leadS = this.notation.timing(3).dwellS;
    let startBeat = Math.max(
      this.nextBeat,
      this.clock.beatAtOrBefore(this.world.timeS + leadS - 1e-9) + 1,
    );
    if (to.schedule.sync && startBeat % 2 !== 0) startBeat++;
    // Nothing planned until then; the pattern's virtual past (for the start-up) is its own.
    const fresh = new ThrowPlan({
      label: 'fresh start',
      startBeat: this.nextBeat,
      period: 1,
      repeats: Infinity,
      sync: false,
      throws: [],
    });
    fresh.switchAt(startBeat, [patternSegment(to, startBeat)]);
    this.plan.restore(fresh);
    this.maxThrow = Math.max(this.maxThrow, to.maxThrow);
    const from = this.pattern;
    this.pattern = to;
    this.startBalls(new ThrowPlan(patternSegment(to, startBeat)), startBeat);
    this.emit({
      timeS: this.world.timeS,
      kind: 'pattern',
      message: `${label}: ${from.normalized} -> ${to.normalized} at beat ${startBeat}: ${why} ${to.normalized} afresh`,
    });
    return { ok: true };
  }

  setPattern(pattern: Pattern | string): { ok: true } | { ok: false; message: string } {
    if (typeof pattern !== 'string') return this.switchTo(pattern, 'pattern switch');
    const r = this.notation.parse(pattern);
    if (!r.ok) return r;
    return this.switchTo(r.pattern, 'pattern switch');
  }

  /**
   * The most balls addBall goes to, and why no more: the first basic pattern whose throw needs a
   * release faster than the body's reach at this hand period, or the notation's limit.
   */
  ballLimit(): { balls: number; reason: string } {
    const from = this.world.throwPointM(0);
    for (let n = 3; n <= NOTATION_MAX_BALLS; n++) {
      const to = this.world.catchPointM((n % 2) as Hand);
      const v = throwVelocityMps(
        from,
        to,
        this.notation.timing(n).flightTimeS,
        this.world.gravityMps2,
      );
      const speed = Math.hypot(v[0], v[1]);
      if (speed > this.reachMps)
        return {
          balls: n - 1,
          reason: `${n - 1} balls is the most this body juggles at a ${this.handPeriodS} s hand period: the ${n} of ${n} balls needs ${speed.toFixed(1)} m/s at release, beyond its reach of about ${this.reachMps.toFixed(1)} m/s`,
        };
    }
    return {
      balls: NOTATION_MAX_BALLS,
      reason: `${NOTATION_MAX_BALLS} balls is the most: going to ${NOTATION_MAX_BALLS + 1} would need a throw of ${NOTATION_MAX_BALLS + 1}, which siteswap cannot write`,
    };
  }

  /** Goes to the basic pattern of one ball more than the pattern juggled (or switched to) now. */
  addBall(): { ok: true } | { ok: false; message: string } {
    const n = this.pattern.balls;
    const limit = this.ballLimit();
    if (n >= limit.balls) return { ok: false, message: `cannot add a ball: ${limit.reason}` };
    const to = this.notation.basic(n + 1);
    if (!to) return { ok: false, message: `there is no basic pattern of ${n + 1} balls` };
    return this.switchTo(to, 'ball added');
  }

  removeBall(): { ok: true } | { ok: false; message: string } {
    const n = this.pattern.balls;
    if (n <= 1) return { ok: false, message: 'there is no ball to put away' };
    const to = this.notation.basic(n - 1);
    if (!to) return { ok: false, message: `there is no basic pattern of ${n - 1} balls` };
    return this.switchTo(to, 'ball removed');
  }
}
