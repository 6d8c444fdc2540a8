/**
 * The style properties an exported SVG needs as presentation attributes: an SVG drawn as an image, or opened
 * as a file, has no access to the page's style sheet, so every computed paint and text style travels with it.
 */
const PROPERTIES = [
  'fill',
  'fill-opacity',
  'stroke',
  'stroke-width',
  'stroke-opacity',
  'stroke-dasharray',
  'stroke-linejoin',
  'stroke-linecap',
  'opacity',
  'visibility',
  'display',
  'font-family',
  'font-size',
  'font-weight',
  'font-style',
  'text-anchor',
  'dominant-baseline',
  'vector-effect',
] as const;

/** A detached copy of the SVG with each element's computed styles written as attributes, sized as it is on screen. */
export function standaloneCopy(svg: SVGSVGElement): SVGSVGElement {
  const view = svg.ownerDocument.defaultView;
  const copy = svg.cloneNode(true) as SVGSVGElement;
  const box = svg.getBoundingClientRect();
  copy.setAttribute('width', String(Math.round(box.width)));
  copy.setAttribute('height', String(Math.round(box.height)));
  // cloneNode keeps document order, so the two element lists pair up one to one.
  const originals = [svg, ...svg.querySelectorAll('*')];
  const copies = [copy, ...copy.querySelectorAll('*')];
  originals.forEach((original, i) => {
    const target = copies[i];
    if (target === undefined || view === null) return;
    const style = view.getComputedStyle(original);
    for (const name of PROPERTIES) {
      const value = style.getPropertyValue(name);
      if (value !== '') target.setAttribute(name, value);
    }
    // Focus and selection rings belong to the screen, not to a picture of the design.
    target.removeAttribute('tabindex');
    target.removeAttribute('class');
  });
  return copy;
}
