// Throw targets from the schedule and the thesis's timing: release velocity between two points for a
// given flight time (thesis eq. 2.2-2.3, generalised to release and catch at different heights).

export const GRAVITY_MPS2 = 9.81;

/**
 * Fastest release this body makes within its torque limits, m/s, as measured in the juggle with the
 * reference controller (docs/director.md): asked for 10.55 (a 10) it gave 10.4, for 11.8 (an 11)
 * 10.8, for 13.0 (a 12) 10.4. Throws that need more fall short.
 */
export const BODY_REACH_MPS = 10.5;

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
