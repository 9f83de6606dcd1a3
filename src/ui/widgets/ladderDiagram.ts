// Ladder diagram of a schedule as SVG: two rails (right hand above, left below), beats along the
// rails, one curve per throw from the throwing hand's beat to the catching hand's beat, coloured by
// orbit. Built with createElementNS and textContent only (no markup from strings).
import type { Schedule } from '../../siteswap/types';
import { orbitColour, throwOrbits } from '../runtime/orbits';
import { svgEl as el } from './svg';

/** Layout in SVG user units. */
const BEAT_SPACING = 34;
const MARGIN_X = 30;
const RAIL_RIGHT_Y = 22;
const RAIL_LEFT_Y = 98;
const HEIGHT = 120;
/** Fewest and most beats drawn (two periods when that fits). */
const MIN_BEATS = 12;
const MAX_BEATS = 24;

export class LadderDiagram {
  private readonly playhead: SVGLineElement;
  private beats = MIN_BEATS;

  constructor(private readonly svg: SVGSVGElement) {
    this.playhead = el('line', { class: 'ladder-playhead', y1: 8, y2: HEIGHT - 8 });
  }

  /**
   * Redraw for `schedule`; `null` shows an empty ladder (invalid pattern). Throws whose index is in
   * `marked` are drawn marked (the transition planner's transition throws).
   */
  draw(schedule: Schedule | null, marked: ReadonlySet<number> = new Set()): void {
    const svg = this.svg;
    while (svg.firstChild) svg.removeChild(svg.firstChild);
    const period = schedule ? Math.max(1, schedule.period) : 1;
    this.beats = Math.min(MAX_BEATS, Math.max(MIN_BEATS, 2 * period));
    const width = MARGIN_X * 2 + (this.beats - 1) * BEAT_SPACING;
    svg.setAttribute('viewBox', `0 0 ${width} ${HEIGHT}`);
    svg.setAttribute('role', 'img');

    for (const [y, label] of [
      [RAIL_RIGHT_Y, 'R'],
      [RAIL_LEFT_Y, 'L'],
    ] as const) {
      svg.appendChild(
        el('line', { class: 'ladder-rail', x1: MARGIN_X, x2: width - MARGIN_X, y1: y, y2: y }),
      );
      const text = el('text', { class: 'ladder-hand', x: 8, y: y + 4 });
      text.textContent = label;
      svg.appendChild(text);
    }
    for (let b = 0; b < this.beats; b++) {
      const x = MARGIN_X + b * BEAT_SPACING;
      svg.appendChild(
        el('line', { class: 'ladder-rung', x1: x, x2: x, y1: RAIL_RIGHT_Y, y2: RAIL_LEFT_Y }),
      );
    }
    if (!schedule) {
      svg.setAttribute('aria-label', 'Ladder diagram: no valid pattern');
      return;
    }
    svg.setAttribute(
      'aria-label',
      `Ladder diagram: ${schedule.throws.length} throws per period of ${schedule.period} beats`,
    );
    const orbits = throwOrbits(schedule);
    // Throws are drawn from before the window to its end and clipped to the rails, so the ladder
    // reads as a steady pattern rather than one that starts and stops.
    const clipId = `ladder-clip-${Math.random().toString(36).slice(2)}`;
    const clip = el('clipPath', { id: clipId });
    clip.appendChild(
      el('rect', { x: MARGIN_X - 4, y: 0, width: width - 2 * MARGIN_X + 8, height: HEIGHT }),
    );
    svg.appendChild(clip);
    const group = el('g', { 'clip-path': `url(#${clipId})` });
    svg.appendChild(group);
    const maxValue = schedule.throws.reduce((m, t) => Math.max(m, t.landBeat - t.beat), 0);
    const firstK = -Math.ceil(maxValue / period) - 1;
    const railY = (hand: number): number => (hand === 0 ? RAIL_RIGHT_Y : RAIL_LEFT_Y);
    // Odd-period async patterns swap hands every period, so each copy flips hands.
    const flipsPerPeriod = !schedule.sync && period % 2 === 1;
    for (let k = firstK; k * period < this.beats; k++) {
      const flip = flipsPerPeriod && Math.abs(k) % 2 === 1 ? 1 : 0;
      schedule.throws.forEach((t, i) => {
        const beat = t.beat + k * period;
        const land = t.landBeat + k * period;
        if (beat >= this.beats || land < 0) return;
        const hand = t.hand ^ flip;
        const dest = t.dest ^ flip;
        const x0 = MARGIN_X + beat * BEAT_SPACING;
        const x1 = MARGIN_X + land * BEAT_SPACING;
        const y0 = railY(hand);
        const y1 = railY(dest);
        // Same-hand throws bulge toward the middle, by more for higher throws; crossings are straight.
        const bulge = hand === dest ? (hand === 0 ? 1 : -1) * Math.min(34, 8 + 5 * t.value) : 0;
        const cx = (x0 + x1) / 2;
        const cy = (y0 + y1) / 2 + bulge;
        const path = el('path', {
          class: k === 0 && marked.has(i) ? 'ladder-throw ladder-marked' : 'ladder-throw',
          d: `M ${x0} ${y0} Q ${cx} ${cy} ${x1} ${y1}`,
          stroke: `#${orbitColour(orbits[i]).toString(16).padStart(6, '0')}`,
        });
        group.appendChild(path);
        if (beat < 0) return;
        const dot = el('circle', { class: 'ladder-dot', cx: x0, cy: y0, r: 4 });
        svg.appendChild(dot);
        const label = el('text', {
          class: 'ladder-value',
          x: x0,
          y: hand === 0 ? y0 - 8 : y0 + 16,
          'text-anchor': 'middle',
        });
        label.textContent = t.value >= 10 ? String.fromCharCode(87 + t.value) : String(t.value);
        svg.appendChild(label);
      });
    }
    svg.appendChild(this.playhead);
  }

  /** Show or hide the playhead (hidden when the beat of the drawn pattern is not known). */
  showPlayhead(on: boolean): void {
    this.playhead.style.display = on ? '' : 'none';
  }

  /** Move the playhead to `beat` (fractional; wraps over the drawn beats). */
  setPlayhead(beat: number): void {
    const b = ((beat % this.beats) + this.beats) % this.beats;
    const x = MARGIN_X + b * BEAT_SPACING;
    this.playhead.setAttribute('x1', x.toFixed(1));
    this.playhead.setAttribute('x2', x.toFixed(1));
  }
}
