import type { Figure, FigurePart } from '../figures/figure';
import type { Design } from '../types';

/*
 * The papers draw some figures as two panels, left beside right, on one polygon (Pitolli Figs. 3, 6 and 7). Such
 * a figure opens side by side: its left part's design carries the right part's scheme as its compare scheme, so
 * that every way of opening it (the figure button, fig= in a link, undo and redo) shows both panels at once.
 * The right part chosen alone still opens in one editor.
 */

/** What each panel of a left/right figure shows, in the words of the paper's caption. */
const SIDE_CAPTIONS: Readonly<Record<string, { readonly left: string; readonly right: string }>> = {
  'pitolli-3': {
    left: 'The first two iterations of Chaikin’s algorithm (11).',
    right: 'The first two iterations of the ternary subdivision scheme (17).',
  },
  'pitolli-6': {
    left: 'The C⁰-curves γ_{h,2,2} for h = 0.75, 0.5 and 0.25, beside the quadratic B-spline curve (thin line).',
    right: 'The C¹-curves γ_{h,2,3} for h = 0.75, 0.5 and 0.25, beside the quadratic B-spline curve (thin line).',
  },
  'pitolli-7': {
    left: 'S_{h,2,2} f for h = 0.5 (solid line) and the quadratic B-spline operator (dashed line).',
    right: 'S_{h,2,3} f for h = 0.5 (solid line).',
  },
};

const samePolygon = (a: Design, b: Design): boolean =>
  a.closed === b.closed && a.ends === b.ends && a.points.length === b.points.length && a.points.every((p, i) => p[0] === b.points[i]![0] && p[1] === b.points[i]![1]);

/** The left and right parts of a figure drawn left beside right on one polygon, or null for any other figure. */
export function figureSides(figure: Figure): { readonly left: FigurePart; readonly right: FigurePart } | null {
  const [left, right, ...rest] = figure.parts;
  if (left?.name !== 'left' || right?.name !== 'right' || rest.length > 0) return null;
  return samePolygon(left.design, right.design) ? { left, right } : null;
}

/** The figure as it opens: a left/right figure's left part side by side with its right part's scheme. */
export function sideBySideFigure(figure: Figure): Figure {
  const sides = figureSides(figure);
  if (sides === null) return figure;
  const left: FigurePart = { ...sides.left, design: { ...sides.left.design, compare: sides.right.design.scheme } };
  return { ...figure, parts: [left, sides.right] };
}

/** The caption of each side while a left/right figure is shown side by side (part 0 with a compare scheme), or null. */
export function sideCaptions(figure: Figure | null, part: number, design: Design): { readonly left: string; readonly right: string } | null {
  if (figure === null || part !== 0 || design.compare === undefined || figureSides(figure) === null) return null;
  return SIDE_CAPTIONS[figure.id] ?? null;
}
