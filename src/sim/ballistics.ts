// Throw targets: the release velocity that carries a ball between two points in a given time
// under gravity and wind (thesis eq. 2.1-2.3, exact for any heights and a constant wind).

/** Thesis eq. 2.1: time in the air of a throw of `value` beats (dwell ratio 0.2 for a 1). */
export function airTimeS(value: number, handPeriodS: number, dwellRatio: number): number {
  return handPeriodS * (0.5 * value - dwellRatio);
}

/**
 * Release velocity (m/s, world frame) from (x0, y0) reaching (x1, y1) after `airTimeS` seconds
 * under gravity g (m/s², downward) and horizontal wind acceleration w. With equal heights and no
 * wind this is thesis eq. 2.2-2.3: v_y = g·T/2, v_x = D/T.
 */
export function ballisticVelocity(
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  airTime: number,
  gravityMps2: number,
  windMps2 = 0,
): { vx: number; vy: number } {
  const t = airTime;
  return {
    vx: (x1 - x0 - 0.5 * windMps2 * t * t) / t,
    vy: (y1 - y0 + 0.5 * gravityMps2 * t * t) / t,
  };
}
