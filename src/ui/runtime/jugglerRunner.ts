// The animation loop shared by the app, the embed page and <cascade-juggler>: fixed 10 ms session
// steps from a StepClock (never a frame delta into physics), then one render of the snapshot.
import type { JugglerSession, SessionEvent, SessionStats } from '../../control/session';
import type { SceneSnapshot } from '../../sim/snapshot';
import { JugglerView, type JugglerViewOptions } from '../../view/jugglerView';
import type { SceneView, ViewMode } from '../../view/sceneView';
import { StepClock } from './stepClock';

/** Frame work times kept for the benchmark (about 10 s at 60 frames a second). */
const FRAME_TIMES_KEPT = 600;

export interface RunnerFrame {
  snapshot: SceneSnapshot;
  stats: SessionStats;
  /** Events drained from the session during this frame. */
  events: SessionEvent[];
  /** Steps run this frame. */
  steps: number;
}

export interface RunnerOptions {
  mode: ViewMode;
  trails: boolean;
  speed: number;
  /** Ball colours for the current frame (by orbit); called once per frame. */
  colours: (snapshot: SceneSnapshot) => readonly number[];
  onFrame?: (frame: RunnerFrame) => void;
  /** A step threw (a bug or a policy failure): the runner pauses and reports it. */
  onError?: (message: string) => void;
  /** Makes the view's renderer (default WebGL; tests pass a fake). */
  renderer?: JugglerViewOptions['renderer'];
  /**
   * Makes the view instead (default: the three.js view on `canvas`); <cascade-juggler> passes the
   * flat Canvas 2D view when it has no WebGL context to spare.
   */
  makeView?: (canvas: HTMLCanvasElement) => SceneView;
}

export class JugglerRunner {
  readonly view: SceneView;
  private session: JugglerSession | null = null;
  private readonly clock = new StepClock();
  private paused = false;
  private speed: number;
  private running = false;
  private lastFrameMs: number | null = null;
  private frameHandle = 0;
  private pendingSingleSteps = 0;
  private resizeObserver: ResizeObserver | null = null;
  /** Frames drawn so far (tests read it to see that the page animates). */
  frames = 0;
  /** Main-thread milliseconds of the latest frames (stepping + render + callbacks), for the benchmark. */
  readonly frameWorkMs: number[] = [];
  /** Milliseconds of each of the latest simulation steps (physics + policies + director). */
  readonly stepMs: number[] = [];
  /** Of which: milliseconds of render + frame callbacks (the rest of the frame's work). */
  readonly renderMs: number[] = [];

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly options: RunnerOptions,
  ) {
    this.view = options.makeView
      ? options.makeView(canvas)
      : new JugglerView(canvas, {
          mode: options.mode,
          trails: options.trails,
          renderer: options.renderer,
        });
    this.speed = options.speed;
    const fit = (): void => this.view.resize(canvas.clientWidth, canvas.clientHeight);
    fit();
    if (typeof ResizeObserver !== 'undefined') {
      this.resizeObserver = new ResizeObserver(fit);
      this.resizeObserver.observe(canvas);
    }
  }

  /** Replace the session being shown (a new pattern start, new period/dwell, new controller). */
  setSession(session: JugglerSession): void {
    this.session = session;
    this.clock.reset();
  }

  getSession(): JugglerSession | null {
    return this.session;
  }

  start(): void {
    if (this.running) return;
    this.running = true;
    this.lastFrameMs = null;
    this.frameHandle = requestAnimationFrame((t) => void this.frame(t));
  }

  stop(): void {
    this.running = false;
    cancelAnimationFrame(this.frameHandle);
  }

  setPaused(paused: boolean): void {
    this.paused = paused;
    this.clock.reset();
  }

  isPaused(): boolean {
    return this.paused;
  }

  /** Run exactly one 10 ms step on the next frame (used while paused). */
  stepOnce(): void {
    this.pendingSingleSteps++;
  }

  setSpeed(speed: number): void {
    this.speed = speed;
  }

  dispose(): void {
    this.stop();
    this.resizeObserver?.disconnect();
    this.view.dispose();
  }

  private record(list: number[], ms: number): void {
    list.push(ms);
    if (list.length > FRAME_TIMES_KEPT) list.shift();
  }

  private async frame(nowMs: number): Promise<void> {
    if (!this.running) return;
    const frameS = this.lastFrameMs === null ? 0 : (nowMs - this.lastFrameMs) / 1000;
    this.lastFrameMs = nowMs;
    const session = this.session;
    const workStartMs = performance.now();
    if (session) {
      let steps = this.paused ? 0 : this.clock.advance(frameS, this.speed);
      steps += this.pendingSingleSteps;
      this.pendingSingleSteps = 0;
      let ran = 0;
      try {
        // Steps are awaited one after another: a policy query is async (onnxruntime-web).
        for (; ran < steps; ran++) {
          const stepStartMs = performance.now();
          await session.step();
          this.record(this.stepMs, performance.now() - stepStartMs);
        }
      } catch (e) {
        this.paused = true;
        this.options.onError?.(
          `The simulation stopped: ${e instanceof Error ? e.message : String(e)}`,
        );
      }
      if (!this.running) return;
      const stepsEndMs = performance.now();
      // The session may have been replaced while stepping; draw whichever is current.
      const current = this.session ?? session;
      const snapshot = current.snapshot();
      this.view.render(snapshot, this.options.colours(snapshot));
      this.frames++;
      this.options.onFrame?.({
        snapshot,
        stats: current.stats(),
        events: current.drainEvents(),
        steps: ran,
      });
      const endMs = performance.now();
      this.record(this.frameWorkMs, endMs - workStartMs);
      this.record(this.renderMs, endMs - stepsEndMs);
    }
    this.frameHandle = requestAnimationFrame((t) => void this.frame(t));
  }
}
