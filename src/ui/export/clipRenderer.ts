// Offscreen rendering for the exports: a detached canvas with its own renderer at the asked size,
// the live view's mode, trails and 3D camera, and a fresh session of the live pattern stepped in
// whole 10 ms steps (never a frame delta), so a clip is the same every time it is made.
import type { SessionOptions } from '../../control/session';
import type { SceneSnapshot } from '../../sim/snapshot';
import type { Pattern } from '../../siteswap/types';
import { JugglerView } from '../../view/jugglerView';
import type { SceneView } from '../../view/sceneView';
import { BallColours } from '../runtime/ballColours';
import { stepOfFrame, type ExportPlan } from './exportSettings';
import { createSession, type Controller } from '../runtime/jugglerFactory';
import { SIM_STEP_S } from '../runtime/stepClock';

/** What an export reads from the page (app.ts supplies it). */
export interface ClipSource {
  /** The pattern the live juggler juggles now, or null when none runs. */
  pattern(): Pattern | null;
  /** Hand period, dwell and wind now set. */
  options(): SessionOptions;
  /** The controller driving the live juggler (learned or reference). */
  controller(): Controller;
  /** The live view: its mode, trails and 3D camera are copied. */
  view(): SceneView;
  trails(): boolean;
  /** The scene on screen now and its ball colours (for the PNG), or null. */
  liveFrame(): { snapshot: SceneSnapshot; colours: readonly number[] } | null;
  /** Stops the live juggler while a clip renders; the function returned starts it again. */
  pauseLive(): () => void;
}

/** A problem to show the user as it is (no "Export failed:" prefix, no stack). */
export class ExportProblem extends Error {}

/** The user pressed Cancel. */
export class ExportCancelled extends Error {
  constructor() {
    super('Export cancelled.');
  }
}

export function throwIfCancelled(signal: AbortSignal): void {
  if (signal.aborted) throw new ExportCancelled();
}

/** Lets the page handle input and paint between frames (a macrotask, not a microtask). */
export function yieldToPage(): Promise<void> {
  const scheduler = (globalThis as { scheduler?: { yield?: () => Promise<void> } }).scheduler;
  if (typeof scheduler?.yield === 'function') return scheduler.yield();
  return new Promise((resolve) => setTimeout(resolve, 0));
}

/** The offscreen canvas pair: WebGL for drawing, 2D for reading the pixels back. */
export class OffscreenStage {
  readonly view: JugglerView;
  /** Holds the latest rendered frame (what video sources and PNGs read). */
  readonly frame: HTMLCanvasElement;
  private readonly gl: HTMLCanvasElement;
  private readonly ctx: CanvasRenderingContext2D;

  constructor(
    source: ClipSource,
    readonly widthPx: number,
    readonly heightPx: number,
  ) {
    this.gl = document.createElement('canvas');
    this.gl.width = widthPx;
    this.gl.height = heightPx;
    const live = source.view();
    this.view = new JugglerView(this.gl, {
      mode: live.getMode(),
      trails: source.trails(),
      pixelRatio: 1,
    });
    this.view.copyCameraFrom(live);
    this.view.resize(widthPx, heightPx);
    this.frame = document.createElement('canvas');
    this.frame.width = widthPx;
    this.frame.height = heightPx;
    const ctx = this.frame.getContext('2d', { willReadFrequently: true });
    if (!ctx) throw new ExportProblem('This browser cannot make a 2D canvas for the export.');
    this.ctx = ctx;
  }

  /** Draws `snapshot` and copies it to `frame` (same task as the render: the buffer is intact). */
  draw(snapshot: SceneSnapshot, colours: readonly number[]): void {
    this.view.render(snapshot, colours);
    this.ctx.drawImage(this.gl, 0, 0);
  }

  /** The latest frame's RGBA bytes (a fresh buffer, free to transfer to a worker). */
  pixels(): Uint8ClampedArray {
    return this.ctx.getImageData(0, 0, this.widthPx, this.heightPx).data;
  }

  dispose(): void {
    this.view.dispose();
  }
}

/**
 * Renders the clip: frame k shows the fresh session after `stepOfFrame(k)` steps. `onFrame` gets
 * each frame in order (await it for back-pressure); the page gets a turn between frames.
 */
export async function renderClip(
  source: ClipSource,
  plan: ExportPlan,
  onFrame: (index: number, stage: OffscreenStage) => Promise<void>,
  signal: AbortSignal,
): Promise<void> {
  const pattern = source.pattern();
  if (!pattern) throw new ExportProblem('Nothing is juggling: start a pattern first.');
  const created = createSession(pattern, source.options(), source.controller());
  if (!created.ok) throw new ExportProblem(`The clip cannot start: ${created.message}`);
  const session = created.session;
  const colours = new BallColours();
  colours.setSchedule(pattern.schedule);
  const stage = new OffscreenStage(source, plan.widthPx, plan.heightPx);
  try {
    let steps = 0;
    for (let k = 0; k < plan.frames; k++) {
      throwIfCancelled(signal);
      const target = stepOfFrame(k, plan.fps);
      try {
        for (; steps < target; steps++) await session.step();
      } catch (e) {
        throw new ExportProblem(
          `The clip’s simulation stopped at ${(steps * SIM_STEP_S).toFixed(2)} s: ${
            e instanceof Error ? e.message : String(e)
          }`,
        );
      }
      colours.observe(session.drainEvents());
      const snapshot = session.snapshot();
      stage.draw(snapshot, colours.forBalls(snapshot.ballCount));
      await onFrame(k, stage);
      await yieldToPage();
    }
  } finally {
    stage.dispose();
  }
}

/** A PNG of the scene on screen now, drawn offscreen at the asked size. */
export async function renderSnapshotPng(
  source: ClipSource,
  widthPx: number,
  heightPx: number,
): Promise<Blob> {
  const live = source.liveFrame();
  if (!live) throw new ExportProblem('Nothing is juggling: start a pattern first.');
  const stage = new OffscreenStage(source, widthPx, heightPx);
  try {
    stage.draw(live.snapshot, live.colours);
    return await new Promise<Blob>((resolve, reject) =>
      stage.frame.toBlob(
        (blob) =>
          blob ? resolve(blob) : reject(new ExportProblem('The browser could not write a PNG.')),
        'image/png',
      ),
    );
  } finally {
    stage.dispose();
  }
}
