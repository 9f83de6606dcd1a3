// Shortest transitions where hands matter (sync, mixed, async <-> sync): a breadth-first search over
// hand-aware states, one beat per layer, each beat either async (the beat-parity hand throws) or a
// sync pair (both hands throw, `x` allowed). Ball counts change as in thesis Fig. 11.
import type { HandState } from './handState';
import type { Hand, TransitionHandThrow } from './types';

/** One beat of a found transition. */
export interface HandBeat {
  beat: number;
  /** Both hands throw (a sync pair); otherwise only the hand of the beat's parity does. */
  sync: boolean;
  /** One entry per throwing hand, right first. */
  hands: TransitionHandThrow[];
}

export interface HandSearchInput {
  start: HandState;
  /** The target state when `to` starts on an even / an odd absolute beat (null: not allowed). */
  goals: [HandState | null, HandState | null];
  startBalls: number;
  targetBalls: number;
  /** Parity of the absolute beat of transition beat 0. */
  startParity: 0 | 1;
  maxThrow: number;
  maxBeats: number;
  maxStates: number;
}

export type HandSearchOutcome =
  { ok: true; beats: HandBeat[] } | { ok: false; statesSearched: number; hitLimit: boolean };

/** A hand's choice on one beat, before the beat number is known. */
interface Choice {
  hand: Hand;
  value: number;
  dest: Hand;
  cross: boolean;
  event: 'throw' | 'add' | 'remove';
  /** Ball count change: +1 add, -1 remove. */
  delta: number;
}

interface Node {
  right: number;
  left: number;
  balls: number;
  depth: number;
  parent: number | string | null;
  move: { sync: boolean; hands: Choice[] } | null;
  /** Tie-breaks among equally short transitions: fewer sync beats, then lower throws. */
  syncBeats: number;
  squares: number;
}

function bit(bits: number, k: number): number {
  return Math.floor(bits / 2 ** k) % 2;
}

/**
 * The choices of `hand` on a beat: the ball that lands is thrown into a free slot or put away; an
 * empty hand throws nothing or gets a new ball. `free(dest, v)` says whether slot v - 1 of `dest`
 * (after the beat's shift) is still free. Sync beats may cross with `x`; async throws may not.
 */
function choicesFor(
  hand: Hand,
  lands: boolean,
  balls: number,
  target: number,
  maxThrow: number,
  crossAllowed: boolean,
  free: (dest: Hand, v: number) => boolean,
): Choice[] {
  const out: Choice[] = [];
  const throwsInto = (event: 'throw' | 'add', delta: number) => {
    for (let v = 1; v <= maxThrow; v++) {
      if (v === 33) continue; // not writable: "x" is the cross mark
      for (const cross of crossAllowed ? [false, true] : [false]) {
        const dest = (hand ^ (v & 1) ^ (cross ? 1 : 0)) as Hand;
        if (free(dest, v)) out.push({ hand, value: v, dest, cross, event, delta });
      }
    }
  };
  if (lands) {
    throwsInto('throw', 0);
    if (balls > target)
      out.push({ hand, value: 0, dest: hand, cross: false, event: 'remove', delta: -1 });
  } else {
    out.push({ hand, value: 0, dest: hand, cross: false, event: 'throw', delta: 0 });
    if (balls < target) throwsInto('add', 1);
  }
  return out;
}

/**
 * Fewest beats from `start` to a goal of the right parity, then fewest sync beats, then the least
 * sum of squared throws. Layer by layer: a state first reached on layer d keeps the best of the
 * layer-d paths into it (a later layer can only be longer).
 */
export function searchHandTransition(input: HandSearchInput): HandSearchOutcome {
  const { start, goals, targetBalls, startParity, maxThrow, maxBeats, maxStates } = input;
  let width = maxThrow;
  for (const s of [start, goals[0], goals[1]])
    if (s) while (2 ** width <= Math.max(s.right, s.left)) width++;
  // Numeric keys while they fit in a double's 53 bits; the parity of the beat is part of the key.
  const scale = 2 ** width;
  const numeric = 2 * width + 1 <= 53;
  const keyOf = (right: number, left: number, parity: number): number | string =>
    numeric ? (right * scale + left) * 2 + parity : `${right},${left},${parity}`;

  const nodes = new Map<number | string, Node>();
  const startKey = keyOf(start.right, start.left, startParity);
  nodes.set(startKey, {
    right: start.right,
    left: start.left,
    balls: input.startBalls,
    depth: 0,
    parent: null,
    move: null,
    syncBeats: 0,
    squares: 0,
  });
  let layer: (number | string)[] = [startKey];
  let found: number | string | null = null;
  for (let depth = 0; ; depth++) {
    const parity = (startParity + depth) % 2;
    const goal = goals[parity];
    if (goal) {
      const k = keyOf(goal.right, goal.left, parity);
      if (nodes.get(k)?.depth === depth) {
        found = k;
        break;
      }
    }
    if (depth >= maxBeats || layer.length === 0 || nodes.size > maxStates) break;
    const next: (number | string)[] = [];
    const offer = (from: number | string, n: Node, sync: boolean, hands: Choice[]) => {
      let right = (n.right - (n.right % 2)) / 2;
      let left = (n.left - (n.left % 2)) / 2;
      let squares = n.squares;
      let balls = n.balls;
      for (const c of hands) {
        balls += c.delta;
        squares += c.value * c.value;
        if (c.value === 0) continue;
        if (c.dest === 0) right += 2 ** (c.value - 1);
        else left += 2 ** (c.value - 1);
      }
      const key = keyOf(right, left, 1 - parity);
      const syncBeats = n.syncBeats + (sync ? 1 : 0);
      const held = nodes.get(key);
      if (held) {
        if (held.depth !== depth + 1) return;
        if (held.syncBeats < syncBeats || (held.syncBeats === syncBeats && held.squares <= squares))
          return;
      } else next.push(key);
      nodes.set(key, {
        right,
        left,
        balls,
        depth: depth + 1,
        parent: from,
        move: { sync, hands },
        syncBeats,
        squares,
      });
    };
    for (const key of layer) {
      if (nodes.size > maxStates) break;
      const n = nodes.get(key) as Node;
      const landR = n.right % 2 === 1;
      const landL = n.left % 2 === 1;
      const shifted: [number, number] = [
        (n.right - (n.right % 2)) / 2,
        (n.left - (n.left % 2)) / 2,
      ];
      const freeIn = (taken: Choice[]) => (dest: Hand, v: number) =>
        bit(shifted[dest], v - 1) === 0 &&
        !taken.some((c) => c.value === v && c.dest === dest && c.value > 0);
      // Async beat: the hand of this beat's parity throws; the other hand must catch nothing.
      const own = parity as Hand;
      if (!(own === 0 ? landL : landR)) {
        const lands = own === 0 ? landR : landL;
        for (const c of choicesFor(own, lands, n.balls, targetBalls, maxThrow, false, freeIn([])))
          offer(key, n, false, [c]);
      }
      // Sync beat: both hands throw, right first; the left hand's choices see the right's throw.
      for (const r of choicesFor(0, landR, n.balls, targetBalls, maxThrow, true, freeIn([]))) {
        const after = n.balls + r.delta;
        for (const l of choicesFor(1, landL, after, targetBalls, maxThrow, true, freeIn([r])))
          offer(key, n, true, [r, l]);
      }
    }
    layer = next;
  }
  if (found === null)
    return { ok: false, statesSearched: nodes.size, hitLimit: nodes.size > maxStates };
  const beats: HandBeat[] = [];
  for (let k: number | string | null = found; k !== null;) {
    const n = nodes.get(k) as Node;
    if (!n.move) break;
    const beat = n.depth - 1;
    beats.push({
      beat,
      sync: n.move.sync,
      hands: n.move.hands.map((c) => ({
        beat,
        hand: c.hand,
        value: c.value,
        dest: c.dest,
        cross: c.cross,
        event: c.event,
      })),
    });
    k = n.parent;
  }
  return { ok: true, beats: beats.reverse() };
}
