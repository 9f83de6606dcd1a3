// Throw targets from the schedule and the thesis's timing: release velocity between two points for a
// given flight time (thesis eq. 2.2-2.3, generalised to release and catch at different heights).

export const GRAVITY_MPS2 = 9.81;

/**
 * Fastest release this body is known to make, m/s: the best stroke a direct search over the arm's
 * joint targets found (src/env/bodyReach.ts `reachTable()`: cross-entropy search from rest at the
 * catch point, 0.1-0.5 s to the release, released within 10 cm of the throw point with under 2 %
 * sideways; 11.6-14.1 m/s over its cases, 14.1 the fastest, replayed by a test). No controller
 * decides it; the scripted reference reaches only about 10.5. A throw that needs more is beyond
 * what this body has been shown to do.
 */
export const BODY_REACH_MPS = 14.1;

/**
 * Velocity (m/s, world frame) that carries a ball from `releaseM` to `catchM` in `flightTimeS`
 * under gravity and a horizontal wind: v_x = (Δx − w·T²/2) / T, v_y = Δy / T + g·T / 2. With
 * Δy = 0 and no wind this is exactly the thesis's eq. 2.2 (v_y = 9.81·T/2) and eq. 2.3 (v_x = D/T).
 */
export function throwVelocityMps(
  releaseM: readonly [number, number],
  catchM: readonly [number, number],
  flightTimeS: number,
  gravityMps2 = GRAVITY_MPS2,
  windMps2 = 0,
): [number, number] {
  if (!(flightTimeS > 0)) throw new RangeError(`flight time must be positive, got ${flightTimeS}`);
  const dx = catchM[0] - releaseM[0] - 0.5 * windMps2 * flightTimeS * flightTimeS;
  const dy = catchM[1] - releaseM[1];
  return [dx / flightTimeS, dy / flightTimeS + (gravityMps2 * flightTimeS) / 2];
}

/** Ballistic position after `tS` seconds from `p0` with velocity `v0`, with a horizontal wind. */
export function ballisticPositionM(
  p0: readonly [number, number],
  v0: readonly [number, number],
  tS: number,
  windMps2 = 0,
  gravityMps2 = GRAVITY_MPS2,
): [number, number] {
  return [
    p0[0] + v0[0] * tS + 0.5 * windMps2 * tS * tS,
    p0[1] + v0[1] * tS - 0.5 * gravityMps2 * tS * tS,
  ];
}

/** Ballistic velocity after `tS` seconds. */
export function ballisticVelocityMps(
  v0: readonly [number, number],
  tS: number,
  windMps2 = 0,
  gravityMps2 = GRAVITY_MPS2,
): [number, number] {
  return [v0[0] + windMps2 * tS, v0[1] - gravityMps2 * tS];
}

/**
 * Time (s) at which a ball released at height `y0` with vertical speed `vy0` comes DOWN through
 * height `yCatch`, or null if it never reaches that height.
 */
export function descendingCrossingTimeS(
  y0: number,
  vy0: number,
  yCatch: number,
  gravityMps2 = GRAVITY_MPS2,
): number | null {
  // y0 + vy0 t - g t²/2 = yCatch  ->  (g/2) t² - vy0 t + (yCatch - y0) = 0; the larger root.
  const a = gravityMps2 / 2;
  const disc = vy0 * vy0 - 4 * a * (yCatch - y0);
  if (disc < 0) return null;
  const t = (vy0 + Math.sqrt(disc)) / (2 * a);
  return t > 0 ? t : null;
}
