// Zoom and pan of an SVG by its viewBox: the mouse wheel zooms about the pointer, a drag pans,
// and zoomBy / reset serve the panel's buttons. One job: the view rectangle.

export interface ViewBox {
  x: number;
  y: number;
  w: number;
  h: number;
}

/** Smallest and largest zoom relative to the whole drawing. */
const MIN_SCALE = 0.25;
const MAX_SCALE = 8;
/** A drag shorter than this (px) is a click, not a pan. */
const DRAG_PX = 3;

export class SvgViewport {
  private home: ViewBox = { x: 0, y: 0, w: 100, h: 100 };
  private view: ViewBox = { ...this.home };
  private drag: { id: number; x: number; y: number; view: ViewBox; moved: boolean } | null = null;

  constructor(private readonly svg: SVGSVGElement) {
    svg.addEventListener('wheel', (e) => this.wheel(e), { passive: false });
    svg.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      this.drag = {
        id: e.pointerId,
        x: e.clientX,
        y: e.clientY,
        view: { ...this.view },
        moved: false,
      };
    });
    svg.addEventListener('pointermove', (e) => this.move(e));
    const end = (e: PointerEvent) => {
      if (this.drag?.id === e.pointerId) this.drag = null;
    };
    svg.addEventListener('pointerup', end);
    svg.addEventListener('pointercancel', end);
  }

  /** A new drawing of `width` × `height` units: shown whole. */
  fit(width: number, height: number): void {
    this.home = { x: 0, y: 0, w: Math.max(1, width), h: Math.max(1, height) };
    this.reset();
  }

  reset(): void {
    this.set({ ...this.home });
  }

  /** Zoom in (factor > 1) or out about a point of the drawing (default: the view's centre). */
  zoomBy(
    factor: number,
    cx = this.view.x + this.view.w / 2,
    cy = this.view.y + this.view.h / 2,
  ): void {
    const scale = this.home.w / (this.view.w / factor);
    if (scale < MIN_SCALE || scale > MAX_SCALE) return;
    const w = this.view.w / factor;
    const h = this.view.h / factor;
    this.set({
      x: cx - ((cx - this.view.x) / this.view.w) * w,
      y: cy - ((cy - this.view.y) / this.view.h) * h,
      w,
      h,
    });
  }

  /** Pan so that the drawing's point (x, y) is in view, centring it if it is not. */
  show(x: number, y: number): void {
    const v = this.view;
    const pad = 0.1;
    if (
      x > v.x + pad * v.w &&
      x < v.x + (1 - pad) * v.w &&
      y > v.y + pad * v.h &&
      y < v.y + (1 - pad) * v.h
    )
      return;
    this.set({ ...v, x: x - v.w / 2, y: y - v.h / 2 });
  }

  /** Zoom relative to the whole drawing (1: all of it). */
  get scale(): number {
    return this.home.w / this.view.w;
  }

  private set(v: ViewBox): void {
    this.view = v;
    this.svg.setAttribute(
      'viewBox',
      `${v.x.toFixed(1)} ${v.y.toFixed(1)} ${v.w.toFixed(1)} ${v.h.toFixed(1)}`,
    );
  }

  /** Client pixels to drawing units of the current view. */
  private unitsPerPixel(): number {
    const r = this.svg.getBoundingClientRect();
    // preserveAspectRatio meet: the larger ratio applies.
    return Math.max(this.view.w / Math.max(1, r.width), this.view.h / Math.max(1, r.height));
  }

  private wheel(e: WheelEvent): void {
    e.preventDefault();
    const r = this.svg.getBoundingClientRect();
    const k = this.unitsPerPixel();
    // The pointer's point in the drawing (centred, as "meet" centres the view box).
    const cx = this.view.x + this.view.w / 2 + (e.clientX - r.left - r.width / 2) * k;
    const cy = this.view.y + this.view.h / 2 + (e.clientY - r.top - r.height / 2) * k;
    this.zoomBy(e.deltaY < 0 ? 1.2 : 1 / 1.2, cx, cy);
  }

  private move(e: PointerEvent): void {
    const d = this.drag;
    if (!d || d.id !== e.pointerId) return;
    const dx = e.clientX - d.x;
    const dy = e.clientY - d.y;
    if (!d.moved && Math.hypot(dx, dy) < DRAG_PX) return;
    if (!d.moved) this.svg.setPointerCapture(e.pointerId);
    d.moved = true;
    const k = this.unitsPerPixel();
    this.set({ ...d.view, x: d.view.x - dx * k, y: d.view.y - dy * k });
  }
}
