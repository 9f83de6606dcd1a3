// The state diagram panel: the state graph (src/siteswap/stateGraph.ts) around the running
// pattern for its ball count and a max throw, drawn in SVG with the pattern's cycle highlighted;
// zoom and pan (svgViewport.ts), and nodes reached by keyboard (one tab stop, arrows between them).
import { buildStateGraph, GRAPH_MAX_THROW, type StateGraph } from '../../siteswap/stateGraph';
import { stateKey, walkOfPattern, walkStates, type SlotWalk } from '../../siteswap/slotWalk';
import type { Pattern } from '../../siteswap/types';
import { byId, svgById } from '../widgets/dom';
import { layoutStates, type StateLayout } from './stateLayout';
import { SvgViewport } from '../widgets/svgViewport';
import { svgEl as el } from '../widgets/svg';

/** Width of a node's box for its label (monospace-ish estimate, SVG units). */
function boxWidth(key: string): number {
  return 14 + 7 * key.length;
}

/** Steps of the pattern's cycle as (from key, throw text, to key). */
function cycleSteps(walk: SlotWalk): { from: string; text: string; to: string }[] {
  const states = walkStates(walk).map((s) => stateKey(walk.mode, s));
  return walk.steps.map((s, i) => ({
    from: states[i],
    text: s.text,
    to: states[(i + 1) % states.length],
  }));
}

export class StateDiagram {
  private readonly svg = svgById('state-diagram');
  private readonly status = byId('states-status');
  private readonly focusText = byId('states-focus');
  private readonly maxInput = byId<HTMLInputElement>('states-max');
  private readonly viewport = new SvgViewport(this.svg);
  private pattern: Pattern | null = null;
  private nodes: SVGGElement[] = [];
  private layout: StateLayout | null = null;
  private graph: StateGraph | null = null;
  private onCycle = new Set<number>();

  constructor() {
    byId('states-zoom-in').addEventListener('click', () => this.viewport.zoomBy(1.25));
    byId('states-zoom-out').addEventListener('click', () => this.viewport.zoomBy(1 / 1.25));
    byId('states-reset').addEventListener('click', () => this.viewport.reset());
    this.maxInput.addEventListener('input', () => this.draw());
  }

  /** The running pattern changed: a fresh graph for its balls, at its own max throw or more. */
  running(pattern: Pattern): void {
    this.pattern = pattern;
    const walk = walkOfPattern(pattern);
    const wanted =
      walk?.mode === 'sync'
        ? Math.max(pattern.maxThrow, pattern.balls + (pattern.balls % 2 === 1 ? 1 : 0))
        : Math.max(pattern.maxThrow, pattern.balls + 1);
    this.maxInput.value = String(Math.min(GRAPH_MAX_THROW, wanted));
    if (wanted > GRAPH_MAX_THROW) this.maxInput.value = String(pattern.maxThrow);
    this.draw();
  }

  private clear(message: string): void {
    this.svg.replaceChildren();
    this.svg.setAttribute('aria-label', 'State diagram: none drawn');
    this.nodes = [];
    this.graph = null;
    this.status.textContent = message;
    this.focusText.textContent = '';
  }

  private draw(): void {
    const p = this.pattern;
    if (!p) return this.clear('No pattern yet.');
    const walk = walkOfPattern(p);
    if (!walk)
      return this.clear(
        `“${p.input}” is a ${p.kind} pattern: the state diagram covers vanilla async and sync patterns without “!”.`,
      );
    const maxThrow = Number(this.maxInput.value.trim());
    if (!Number.isInteger(maxThrow) || maxThrow < p.maxThrow)
      return this.clear(
        `The max throw must be a whole number of at least ${p.maxThrow} (the pattern’s highest throw).`,
      );
    const built = buildStateGraph({ mode: walk.mode, balls: p.balls, maxThrow });
    if (!built.ok) return this.clear(`No diagram: ${built.message}.`);
    const graph = built.graph;
    const layout = layoutStates(graph);
    this.graph = graph;
    this.layout = layout;
    const steps = cycleSteps(walk);
    const cycleEdges = new Set(steps.map((s) => `${s.from}|${s.text}|${s.to}`));
    this.onCycle = new Set(steps.map((s) => graph.index.get(s.from) ?? -1));
    this.svg.replaceChildren();
    const defs = el('defs', {});
    for (const [id, cls] of [
      ['state-arrow', 'state-arrow'],
      ['state-arrow-cycle', 'state-arrow cycle'],
    ]) {
      const marker = el('marker', {
        id,
        viewBox: '0 0 10 10',
        refX: 9,
        refY: 5,
        markerWidth: 6,
        markerHeight: 6,
        orient: 'auto-start-reverse',
      });
      marker.appendChild(el('path', { d: 'M 0 0 L 10 5 L 0 10 z', class: cls }));
      defs.appendChild(marker);
    }
    this.svg.appendChild(defs);
    const edgeLayer = el('g', { class: 'state-edges' });
    const labelLayer = el('g', { class: 'state-edge-labels' });
    for (const e of graph.edges) {
      const cycle = cycleEdges.has(`${graph.nodes[e.from].key}|${e.text}|${graph.nodes[e.to].key}`);
      const a = layout.places[e.from];
      const b = layout.places[e.to];
      let d: string;
      let lx: number;
      let ly: number;
      if (e.from === e.to) {
        const top = a.y - 12;
        d = `M ${a.x - 8} ${top} C ${a.x - 26} ${top - 30}, ${a.x + 26} ${top - 30}, ${a.x + 8} ${top}`;
        lx = a.x;
        ly = top - 26;
      } else {
        // Bend every edge to its left so a pair of opposite edges does not overlap.
        const mx = (a.x + b.x) / 2;
        const my = (a.y + b.y) / 2;
        const len = Math.hypot(b.x - a.x, b.y - a.y) || 1;
        const bend = 0.18 * len;
        const cx = mx + ((b.y - a.y) / len) * bend;
        const cy = my - ((b.x - a.x) / len) * bend;
        // End at the box's edge: stop short of the target's centre.
        const wx = boxWidth(graph.nodes[e.to].key) / 2 + 2;
        const ex = b.x - Math.sign(b.x - cx) * Math.min(wx, Math.abs(b.x - cx));
        const ey = b.y - Math.sign(b.y - cy) * Math.min(13, Math.abs(b.y - cy));
        d = `M ${a.x} ${a.y} Q ${cx.toFixed(1)} ${cy.toFixed(1)} ${ex.toFixed(1)} ${ey.toFixed(1)}`;
        lx = (a.x + 2 * cx + b.x) / 4;
        ly = (a.y + 2 * cy + b.y) / 4;
      }
      const path = el('path', {
        d,
        class: cycle ? 'state-edge cycle' : 'state-edge',
        'marker-end': `url(#${cycle ? 'state-arrow-cycle' : 'state-arrow'})`,
      });
      path.dataset.throw = e.text;
      (cycle ? labelLayer : edgeLayer).appendChild(path);
      if (cycle) {
        const label = el('text', { x: lx.toFixed(1), y: ly.toFixed(1), class: 'state-edge-label' });
        label.textContent = e.text;
        labelLayer.appendChild(label);
      }
    }
    this.svg.append(edgeLayer, labelLayer);
    const nodeLayer = el('g', { class: 'state-nodes' });
    this.nodes = graph.nodes.map((n, i) => {
      const at = layout.places[i];
      const w = boxWidth(n.key);
      const g = el('g', {
        class: `state-node${this.onCycle.has(i) ? ' cycle' : ''}${n.ground ? ' ground' : ''}`,
        transform: `translate(${at.x} ${at.y})`,
        tabindex: -1,
        role: 'button',
        'aria-label': this.describe(i),
      });
      g.dataset.state = n.key;
      g.appendChild(el('rect', { x: -w / 2, y: -12, width: w, height: 24, rx: 6 }));
      const t = el('text', { x: 0, y: 4, 'text-anchor': 'middle' });
      t.textContent = n.key;
      g.appendChild(t);
      g.addEventListener('keydown', (e) => this.key(e, i));
      g.addEventListener('focus', () => this.focused(i));
      g.addEventListener('click', () => g.focus());
      nodeLayer.appendChild(g);
      return g;
    });
    this.svg.appendChild(nodeLayer);
    const first = graph.index.get(steps[0].from) ?? 0;
    this.nodes[first].setAttribute('tabindex', '0');
    this.svg.setAttribute('role', 'group');
    this.svg.setAttribute(
      'aria-label',
      `State diagram: ${graph.nodes.length} states of ${p.balls} balls with throws up to ${maxThrow}; the pattern’s ${steps.length} throws are highlighted`,
    );
    this.viewport.fit(layout.width, layout.height);
    this.status.textContent = `${graph.nodes.length} states, ${graph.edges.length} throws between them; ${p.input} visits ${this.onCycle.size} (highlighted). Arrow keys move between states.`;
    this.focusText.textContent = '';
  }

  private describe(i: number): string {
    const g = this.graph!;
    const n = g.nodes[i];
    const out = g.edges
      .filter((e) => e.from === i)
      .map((e) => `${e.text} to ${g.nodes[e.to].key}`)
      .join(', ');
    const tags = [n.ground ? 'ground state' : '', this.onCycle.has(i) ? 'on the pattern' : '']
      .filter((t) => t)
      .join(', ');
    return `State ${n.key}${tags ? ` (${tags})` : ''}: throws ${out || 'none'}`;
  }

  private focused(i: number): void {
    for (const n of this.nodes) n.setAttribute('tabindex', '-1');
    this.nodes[i].setAttribute('tabindex', '0');
    const at = this.layout!.places[i];
    this.viewport.show(at.x, at.y);
    this.focusText.textContent = this.describe(i);
  }

  private key(e: KeyboardEvent, i: number): void {
    const order = this.layout!.order;
    const at = order.indexOf(i);
    let next: number | null = null;
    if (e.key === 'ArrowRight' || e.key === 'ArrowDown') next = order[(at + 1) % order.length];
    else if (e.key === 'ArrowLeft' || e.key === 'ArrowUp')
      next = order[(at - 1 + order.length) % order.length];
    else if (e.key === 'Home') next = order[0];
    else if (e.key === 'End') next = order[order.length - 1];
    else if (e.key === '+' || e.key === '=') this.viewport.zoomBy(1.25);
    else if (e.key === '-') this.viewport.zoomBy(1 / 1.25);
    else return;
    e.preventDefault();
    if (next !== null) this.nodes[next].focus();
  }
}
