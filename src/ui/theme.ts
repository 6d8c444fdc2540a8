import type { DrawingPalette } from './toolbar/svgDocument';

/**
 * The page's palette lives in CSS custom properties (styles/variables.css). Code that writes colours into a file
 * (an exported SVG or PNG) reads them here, and reads the light theme: a figure for a paper or a slide is drawn dark
 * on white whatever the screen shows.
 */

/** The computed value of a custom property such as '--curve' on an element, trimmed. */
export function cssVariable(element: Element, name: string): string {
  const view = element.ownerDocument.defaultView;
  return view === null ? '' : view.getComputedStyle(element).getPropertyValue(name).trim();
}

/**
 * Runs draw with the light palette in force and returns what it returns. Computed styles read synchronously inside
 * draw are the light ones; the page never repaints in between, so nothing flickers.
 */
export function withLightTheme<T>(doc: Document, draw: () => T): T {
  const root = doc.documentElement;
  const previous = root.getAttribute('data-theme');
  root.setAttribute('data-theme', 'light');
  try {
    return draw();
  } finally {
    if (previous === null) root.removeAttribute('data-theme');
    else root.setAttribute('data-theme', previous);
  }
}

/** The light palette's colour for each role an exported drawing uses: the curve, the polygon, the ground, the text, the overlays and each pin. */
export function exportPalette(doc: Document): DrawingPalette {
  return withLightTheme(doc, () => {
    const root = doc.documentElement;
    const read = (name: string) => cssVariable(root, name);
    return {
      curve: read('--curve'),
      control: read('--control'),
      paper: read('--paper'),
      ink: read('--ink'),
      overlay: read('--overlay'),
      pins: [1, 2, 3, 4].map((k) => read(`--pin-${k}`)),
    };
  });
}
