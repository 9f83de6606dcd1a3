// Where the state diagram puts its nodes: one column per number of throws from the ground state,
// the states of a column stacked in key order. Pure: graph in, positions (SVG units) out.
import { stepsFromNodes, type StateGraph } from '../../siteswap/stateGraph';

export const COLUMN_GAP = 130;
export const ROW_GAP = 46;
export const MARGIN = 50;

export interface NodePlace {
  x: number;
  y: number;
  /** Throws from the ground state. */
  column: number;
}

export interface StateLayout {
  places: NodePlace[];
  width: number;
  height: number;
  /** Node indices in reading order (column by column, top to bottom): the keyboard's order. */
  order: number[];
}

export function layoutStates(graph: StateGraph): StateLayout {
  const ground = graph.nodes.flatMap((n, i) => (n.ground ? [i] : []));
  const dist = stepsFromNodes(graph, ground);
  const finite = dist.map((d) => (Number.isFinite(d) ? d : 0));
  const columns = new Map<number, number[]>();
  finite.forEach((d, i) => columns.set(d, [...(columns.get(d) ?? []), i]));
  const places: NodePlace[] = new Array(graph.nodes.length);
  const order: number[] = [];
  let rows = 0;
  for (const c of [...columns.keys()].sort((a, b) => a - b)) {
    const members = columns
      .get(c)!
      .sort((a, b) => graph.nodes[a].key.localeCompare(graph.nodes[b].key));
    rows = Math.max(rows, members.length);
    members.forEach((n, r) => {
      places[n] = { x: MARGIN + c * COLUMN_GAP, y: MARGIN + r * ROW_GAP, column: c };
      order.push(n);
    });
  }
  const cols = Math.max(...finite, 0) + 1;
  return {
    places,
    order,
    width: 2 * MARGIN + (cols - 1) * COLUMN_GAP,
    height: 2 * MARGIN + Math.max(0, rows - 1) * ROW_GAP,
  };
}
