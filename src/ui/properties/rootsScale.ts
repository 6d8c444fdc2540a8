import { scaleLinear, type ScaleLinear } from 'd3-scale';
import type { Complex } from '../../core/index';

/** The plot is a square of this many viewBox units, with PAD units kept free on each side for labels. */
export const ROOTS_SIZE = 240;
export const ROOTS_PAD = 26;

/** Half-widths the plot may take: it always shows the unit circle, and at most ±4 so that the circle stays readable. */
export const EXTENTS = [1.25, 1.5, 2, 2.5, 3, 4] as const;
export const MAX_EXTENT = 4;
/** Each root keeps this share of the half-width free around it, so that no dot sits on the frame. */
const MARGIN = 1.1;
/** A root beyond the plot is drawn this far out along its ray, on the inside of the frame. */
const EDGE = 0.94;

/** The smallest half-width in EXTENTS whose square [−R, R]² holds every root with a margin; the largest if none does. */
export function rootsExtent(roots: readonly Complex[]): number {
  let reach = 0;
  for (const z of roots) reach = Math.max(reach, Math.abs(z.re), Math.abs(z.im));
  const needed = MARGIN * reach;
  return EXTENTS.find((extent) => extent >= needed) ?? MAX_EXTENT;
}

export interface RootsScales {
  readonly extent: number;
  /** Re z → viewBox x. */
  readonly x: ScaleLinear<number, number>;
  /** Im z → viewBox y, upwards. */
  readonly y: ScaleLinear<number, number>;
}

/** The square plot's scales for half-width `extent`, with equal units on both axes so that the unit circle is round. */
export function rootsScales(extent: number): RootsScales {
  const low = ROOTS_PAD;
  const high = ROOTS_SIZE - ROOTS_PAD;
  return {
    extent,
    x: scaleLinear().domain([-extent, extent]).range([low, high]),
    y: scaleLinear().domain([-extent, extent]).range([high, low]),
  };
}

/** Where a root is drawn: itself when it fits in [−R, R]², else on its ray just inside the frame, marked as clamped. */
export function placeRoot(z: Complex, extent: number): { readonly re: number; readonly im: number; readonly clamped: boolean } {
  const reach = Math.max(Math.abs(z.re), Math.abs(z.im));
  if (reach <= extent) return { re: z.re, im: z.im, clamped: false };
  const t = (EDGE * extent) / reach;
  return { re: t * z.re, im: t * z.im, clamped: true };
}
