// The front view's window onto the juggler, in metres: the whole body and every airborne ball,
// zooming out at once and back in slowly. Shared by the three.js view's orthographic camera and the
// flat Canvas 2D view, so both frame the juggler alike. Pure: no three.js, no DOM.
import { BALL_STORED, type SceneSnapshot } from '../sim/snapshot';

/** Smallest height the front view shows, metres: the juggler's body plus a margin. */
const MIN_VIEW_HEIGHT_M = 2.1;
/** Margin kept above the highest ball in the front view, metres. */
const VIEW_TOP_MARGIN_M = 0.3;
/** How fast the view zooms to follow the balls, per second (exponential smoothing rate). */
const VIEW_FOLLOW_RATE_PER_S = 2;

export interface FrameBounds {
  left: number;
  right: number;
  top: number;
  bottom: number;
}

export class FrontFrame {
  /** Current top of the view, metres (smoothed towards what the balls need). */
  private viewTopM = MIN_VIEW_HEIGHT_M;
  private lastTimeS = 0;

  /** The window for `snap` on a `width` × `height` surface (any unit: only the aspect counts). */
  update(snap: SceneSnapshot, width: number, height: number): FrameBounds {
    let top = MIN_VIEW_HEIGHT_M;
    let halfWidth = 1.0;
    for (let i = 0; i < snap.ballCount; i++) {
      if (snap.ballState[i] === BALL_STORED) continue;
      top = Math.max(top, snap.balls[i * 4 + 1] + VIEW_TOP_MARGIN_M);
      halfWidth = Math.max(halfWidth, Math.abs(snap.balls[i * 4]) + VIEW_TOP_MARGIN_M);
    }
    const dt = Math.min(0.1, Math.max(0, snap.timeS - this.lastTimeS));
    this.lastTimeS = snap.timeS;
    // Zoom out at once (never lose a ball), zoom back in slowly.
    if (top > this.viewTopM) this.viewTopM = top;
    else this.viewTopM += (top - this.viewTopM) * (1 - Math.exp(-VIEW_FOLLOW_RATE_PER_S * dt));
    const bottom = -0.1;
    const viewH = this.viewTopM - bottom;
    const aspect = width / height;
    const halfW = Math.max(halfWidth, (viewH * aspect) / 2);
    const halfH = Math.max(viewH / 2, halfW / aspect);
    const centreY = bottom + halfH;
    return { left: -halfW, right: halfW, top: centreY + halfH, bottom: centreY - halfH };
  }
}
