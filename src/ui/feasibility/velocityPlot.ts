// Live plot on a 2D canvas: vertical release speed wanted vs achieved for recent throws (m/s), so a
// juggler sees whether the arm reaches the throw the schedule asks for.

/** Throws kept in the plot. */
const MAX_POINTS = 40;

interface ThrowPoint {
  wantedMps: number;
  achievedMps: number;
}

export class VelocityPlot {
  private readonly points: ThrowPoint[] = [];
  private readonly ctx: CanvasRenderingContext2D | null;

  constructor(private readonly canvas: HTMLCanvasElement) {
    this.ctx = canvas.getContext('2d');
  }

  clear(): void {
    this.points.length = 0;
    this.draw();
  }

  /** Add one throw: wanted and achieved release velocity [vx, vy], m/s. */
  add(wanted: readonly [number, number], achieved: readonly [number, number]): void {
    this.points.push({ wantedMps: wanted[1], achievedMps: achieved[1] });
    if (this.points.length > MAX_POINTS) this.points.shift();
  }

  draw(): void {
    const ctx = this.ctx;
    if (!ctx) return;
    const dpr = Math.min(2, globalThis.devicePixelRatio || 1);
    const w = Math.max(1, Math.floor(this.canvas.clientWidth * dpr));
    const h = Math.max(1, Math.floor(this.canvas.clientHeight * dpr));
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const cw = w / dpr;
    const ch = h / dpr;
    ctx.clearRect(0, 0, cw, ch);
    const left = 34;
    const bottom = ch - 16;
    const top = 8;
    const right = cw - 8;
    let maxV = 4;
    for (const p of this.points) maxV = Math.max(maxV, p.wantedMps, p.achievedMps);
    maxV = Math.ceil(maxV / 2) * 2;
    const yOf = (v: number): number => bottom - (Math.max(0, v) / maxV) * (bottom - top);
    const xOf = (i: number): number => left + (i / Math.max(1, MAX_POINTS - 1)) * (right - left);

    ctx.strokeStyle = '#c9c2b4';
    ctx.fillStyle = '#5b6473';
    ctx.font = '10px system-ui, sans-serif';
    ctx.lineWidth = 1;
    for (let v = 0; v <= maxV; v += maxV / 4) {
      const y = yOf(v);
      ctx.beginPath();
      ctx.moveTo(left, y);
      ctx.lineTo(right, y);
      ctx.stroke();
      ctx.fillText(v.toFixed(0), 4, y + 3);
    }
    ctx.fillText('m/s', 4, ch - 3);
    const series = (key: keyof ThrowPoint, colour: string, dashed: boolean): void => {
      ctx.strokeStyle = colour;
      ctx.fillStyle = colour;
      ctx.lineWidth = 2;
      ctx.setLineDash(dashed ? [4, 3] : []);
      ctx.beginPath();
      this.points.forEach((p, i) =>
        i === 0 ? ctx.moveTo(xOf(i), yOf(p[key])) : ctx.lineTo(xOf(i), yOf(p[key])),
      );
      ctx.stroke();
      ctx.setLineDash([]);
      this.points.forEach((p, i) => ctx.fillRect(xOf(i) - 2, yOf(p[key]) - 2, 4, 4));
    };
    series('wantedMps', '#2f7fd1', true);
    series('achievedMps', '#d94f30', false);
  }
}
