// What the animation loop needs from a view of the juggler, whatever draws it: three.js on WebGL
// (jugglerView.ts) or the flat Canvas 2D front view (flatView.ts) used when no WebGL context is to be had.
import type { SceneSnapshot } from '../sim/snapshot';

export type ViewMode = '2d' | '3d';

export interface SceneView {
  /** Draw one frame of `snap`; `colours[i]` is ball i's colour (0xRRGGBB). */
  render(snap: SceneSnapshot, colours: readonly number[]): void;
  /** Match the drawing buffer to the canvas's CSS size (call on resize). */
  resize(widthPx: number, heightPx: number): void;
  setMode(mode: ViewMode): void;
  getMode(): ViewMode;
  setTrails(on: boolean): void;
  /** Frees what the view holds (a WebGL context included). */
  dispose(): void;
}
