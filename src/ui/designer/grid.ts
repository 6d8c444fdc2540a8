import { MAX_GRID_LINES, POINT_GRID } from '../../core/budgets';
import type { Point } from '../../state/types';
import { toData, type ViewTransform } from '../editor/viewTransform';

/** Fewest screen pixels between grid lines: closer lines would crowd the labels. */
export const MIN_GRID_PIXELS = 32;

const power = (e: number): number => (e >= 0 ? 10 ** e : 1 / 10 ** -e);

/**
 * The grid spacing at zoom k (pixels per data unit): the smallest 1, 2 or 5 × 10^e at least `minPixels`
 * apart on screen, and never finer than the 1e-4 grid points are stored on, so a snapped point stays exact.
 */
export function gridStep(k: number, minPixels = MIN_GRID_PIXELS): number {
  const wanted = Math.max(minPixels / k, POINT_GRID);
  let e = Math.floor(Math.log10(wanted));
  for (;;) {
    for (const m of [1, 2, 5]) {
      const step = m * power(e);
      // The tolerance lets 10^e computed with rounding count as ≥ itself.
      if (step >= wanted * (1 - 1e-12)) return step;
    }
    e += 1;
  }
}

/** The nearest grid point to p, for spacing `step`. */
export function snapToGrid([x, y]: Point, step: number): Point {
  return [Math.round(x / step) * step + 0, Math.round(y / step) * step + 0];
}

/** The multiples of step in [low, high], at most MAX_GRID_LINES of them. */
export function multiplesIn(low: number, high: number, step: number): number[] {
  const first = Math.ceil(low / step);
  const last = Math.floor(high / step);
  const values: number[] = [];
  for (let n = first; n <= last && values.length < MAX_GRID_LINES; n++) values.push(n * step + 0);
  return values;
}

/** The grid lines crossing a width × height view: x values of the vertical lines, y values of the horizontal ones. */
export function gridLines(t: ViewTransform, width: number, height: number, step: number): { readonly xs: number[]; readonly ys: number[] } {
  const [left, top] = toData(t, [0, 0]);
  const [right, bottom] = toData(t, [width, height]);
  return { xs: multiplesIn(left, right, step), ys: multiplesIn(bottom, top, step) };
}

/** A grid value written with as many decimals as the spacing needs ("0.2", "-1.5", "20"); zero is "0". */
export function gridLabel(value: number, step: number): string {
  // Grid values are multiples of step: anything nearer zero than half a step is zero.
  if (Math.abs(value) < step / 2) return '0';
  const decimals = Math.max(0, Math.ceil(-Math.log10(step) - 1e-9));
  const text = value.toFixed(Math.min(decimals, 20));
  return /^-0(\.0*)?$/.test(text) ? text.slice(1) : text;
}
