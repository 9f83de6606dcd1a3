// Transition throws for the director, from the siteswap library's findTransition (async, sync and
// mixed): every hand's action on every transition beat -- a throw, a ball put away (remove), or a
// new ball tossed in and thrown (add).
import { findTransition } from '../../siteswap';
import type { Hand, Pattern } from '../../siteswap/types';

export interface DirectorTransitionThrow {
  /** Beat offset from the first transition beat. */
  beat: number;
  hand: Hand;
  /** 0 with event 'remove': the ball is put away; 0 with 'throw': the hand has nothing to throw. */
  value: number;
  dest: Hand;
  event: 'throw' | 'add' | 'remove';
}

export type DirectorTransition =
  | { ok: true; beats: number; throws: DirectorTransitionThrow[]; text: string }
  | { ok: false; message: string };

/** The transition from `from` (after whole periods) to `to`, starting on a beat of `startParity`. */
export function directorTransition(
  from: Pattern,
  to: Pattern,
  startParity: 0 | 1,
): DirectorTransition {
  const r = findTransition(from, to, { startParity });
  if (!r.ok) return { ok: false, message: r.issues.map((i) => i.message).join('; ') };
  const t = r.value;
  return {
    ok: true,
    beats: t.beats,
    throws: t.hands.map((h) => ({
      beat: h.beat,
      hand: h.hand,
      value: h.value,
      dest: h.dest,
      event: h.event,
    })),
    text: t.text,
  };
}
