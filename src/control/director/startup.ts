// Start-up and fed balls: how the pattern's state is reached from balls in the hands.
// The pattern is extended into the past (beats < 0) as if it had been running; each ball due at a
// beat >= 0 came from one of those virtual throws. The first ball due in each hand starts in that
// hand; the others are fed in along the very trajectory their virtual throw would have given them,
// so they arrive exactly on the beats the pattern's state says.
import type { Hand } from '../../siteswap/types';
import type { ThrowPlan } from './plan';

/** A ball that enters the scene along a throw nobody in the scene made. */
export interface FedBall {
  /** The virtual throw: thrower, beat, value, destination; landBeat = beat + value. */
  beat: number;
  hand: Hand;
  value: number;
  dest: Hand;
  landBeat: number;
}

export interface StartupPlan {
  /** Ball due first in each hand: it starts held there, to be thrown on `beat`. */
  held: { hand: Hand; beat: number }[];
  /** Balls fed in along virtual throws, in order of their release beat. */
  fed: FedBall[];
}

/** First beat >= `atBeat` with anything planned for `hand` (within a horizon), or NaN. */
function firstEntryBeat(plan: ThrowPlan, hand: Hand, atBeat: number, horizon: number): number {
  for (let b = atBeat; b < atBeat + 2 * horizon + 4; b++)
    if (plan.throwsAt(b).some((t) => t.hand === hand)) return b;
  return Number.NaN;
}

/**
 * Balls at beat `atBeat` (default 0) of `plan`: from the plan's own throws on the `lookback` beats
 * before it that are due at or after it. `lookback` must be at least the largest throw value.
 */
export function startupPlan(plan: ThrowPlan, lookback: number, atBeat = 0): StartupPlan {
  const due: FedBall[] = [];
  for (let b = atBeat - lookback; b < atBeat; b++)
    for (const t of plan.throwsAt(b))
      if (t.kind !== 'store' && t.landBeat >= atBeat)
        due.push({ beat: b, hand: t.hand, value: t.value, dest: t.dest, landBeat: t.landBeat });
  const held: StartupPlan['held'] = [];
  const fed: FedBall[] = [];
  for (const hand of [0, 1] as Hand[]) {
    const mine = due.filter((d) => d.dest === hand).sort((a, b) => a.landBeat - b.landBeat);
    if (mine.length === 0) continue;
    // Hold it only if it is the ball of this hand's first throw: a hand that first catches a ball
    // thrown during the run (801: the 1 reaches the empty left hand before its own ball is due)
    // would otherwise need two balls at once; its own ball is fed in like the others.
    if (mine[0].landBeat === firstEntryBeat(plan, hand, atBeat, lookback)) {
      held.push({ hand, beat: mine[0].landBeat });
      fed.push(...mine.slice(1));
    } else fed.push(...mine);
  }
  fed.sort((a, b) => a.beat - b.beat || a.hand - b.hand);
  return { held, fed };
}
