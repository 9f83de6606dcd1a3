// Building SVG elements in the page: one helper for the ladder and the state diagram.

export const SVG_NS = 'http://www.w3.org/2000/svg';

/** A new SVG element `name` with the given attributes. */
export function svgEl<K extends keyof SVGElementTagNameMap>(
  name: K,
  attrs: Record<string, string | number>,
): SVGElementTagNameMap[K] {
  const node = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, String(v));
  return node;
}
