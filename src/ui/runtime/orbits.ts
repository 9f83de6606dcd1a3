// Orbits of a siteswap schedule (the throws a ball cycles through), used to colour balls and the
// ladder diagram by orbit. Pure: Schedule in, orbit index per throw out.
import type { Schedule, ScheduledThrow } from '../../siteswap/types';

/** One colour per orbit, chosen to stay distinct for the first ten orbits (0xRRGGBB). */
export const ORBIT_COLOURS: readonly number[] = [
  0xd94f30, 0x2f7fd1, 0x2e9e57, 0xe0a21b, 0x8e4cc9, 0x1fa5a5, 0xd1477f, 0x6f7f1f, 0x7f4f2f,
  0x4f4f9f,
];

export function orbitColour(orbit: number): number {
  return ORBIT_COLOURS[
    ((orbit % ORBIT_COLOURS.length) + ORBIT_COLOURS.length) % ORBIT_COLOURS.length
  ];
}

/** Async siteswap orbits are defined on beats alone (hands alternate); sync ones per hand. */
function slotKey(beat: number, hand: number, period: number, sync: boolean): string {
  const b = ((beat % period) + period) % period;
  return sync ? `${b}:${hand}` : `${b}`;
}

/**
 * Orbit index of each throw in `schedule.throws` (same order), numbered by first appearance.
 * A ball thrown from slot (beat[, hand]) is next thrown from slot (landBeat mod period[, dest]); slots
 * joined this way (union–find, so multiplex slots that merge orbits are handled) form one orbit.
 */
export function throwOrbits(schedule: Schedule): number[] {
  const period = Math.max(1, schedule.period);
  const parent = new Map<string, string>();
  const find = (k: string): string => {
    let root = k;
    while (parent.get(root) !== root) root = parent.get(root) ?? root;
    parent.set(k, root);
    return root;
  };
  const add = (k: string): void => {
    if (!parent.has(k)) parent.set(k, k);
  };
  for (const t of schedule.throws) {
    const from = slotKey(t.beat, t.hand, period, schedule.sync);
    const to = slotKey(t.landBeat, t.dest, period, schedule.sync);
    add(from);
    add(to);
    const a = find(from);
    const b = find(to);
    if (a !== b) parent.set(b, a);
  }
  const orbitOfRoot = new Map<string, number>();
  return schedule.throws.map((t) => {
    const root = find(slotKey(t.beat, t.hand, period, schedule.sync));
    let orbit = orbitOfRoot.get(root);
    if (orbit === undefined) {
      orbit = orbitOfRoot.size;
      orbitOfRoot.set(root, orbit);
    }
    return orbit;
  });
}

/**
 * Orbit of a throw the director reports by hand and value (its events carry no beat): the first
 * scheduled throw with that hand and value, else the first with that value; -1 when none matches
 * (a transition or start-up throw that is not part of the pattern).
 */
export function orbitOfThrow(
  schedule: Schedule,
  orbits: readonly number[],
  hand: number | undefined,
  value: number | undefined,
): number {
  const match = (pred: (t: ScheduledThrow) => boolean): number => {
    const i = schedule.throws.findIndex(pred);
    return i < 0 ? -1 : orbits[i];
  };
  const byHand = match((t) => t.value === value && t.hand === hand);
  return byHand >= 0 ? byHand : match((t) => t.value === value);
}
