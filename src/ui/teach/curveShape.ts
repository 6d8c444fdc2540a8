import { turning, turnsAgainst, type Turning } from '../../core/index';
import type { Point } from '../../state/types';
import type { CurveCheck } from '../format/verdict';

/** The curve check with the curve's sample indices where it turns against the polygon (all of them, for the marks). */
export interface CurveShape extends CurveCheck {
  readonly sites: readonly number[];
  /** How the limit curve turns (null: too few samples), for the badges that say it. */
  readonly limit: Turning | null;
}

/**
 * How many stretches the sites form: sites closer than `gap` samples (half a parameter unit) are one stretch, so
 * that a curve that wiggles at every grid point counts as one place, not as many as the grid has points.
 */
export function stretches(sites: readonly number[], count: number, closed: boolean, gap: number): number {
  let runs = sites.filter((site, k) => k === 0 || site - sites[k - 1]! > gap).length;
  if (closed && runs > 1 && sites[0]! + count - sites[sites.length - 1]! <= gap) runs--;
  return runs;
}

let memo: { points: readonly Point[]; curve: Float64Array; closed: boolean; shape: CurveShape } | null = null;

/**
 * Whether the limit curve keeps the polygon's convexity (closed) or its turning one way (open), and where it does
 * not. One answer per drawn frame: the Properties panel, the badges and the editor's marks share it.
 */
export function curveShape(points: readonly Point[], curve: Float64Array, closed: boolean): CurveShape {
  if (memo !== null && memo.points === points && memo.curve === curve && memo.closed === closed) return memo.shape;
  const polygon = turning(Float64Array.from(points.flat()), closed);
  const polygonConvex = closed ? polygon.convex : polygon.oneWay && polygon.direction !== 0;
  const limit = curve.length >= 6 ? turning(curve, closed) : null;
  const curveConvex = limit !== null && (closed ? limit.convex : limit.oneWay);
  const direction = polygon.direction === 0 ? null : polygon.direction;
  const sites = polygonConvex && !curveConvex && direction !== null && curve.length >= 6 ? turnsAgainst(curve, closed, direction) : [];
  const count = curve.length / 2;
  const perUnit = count / Math.max(1, points.length);
  const shape: CurveShape = { closed, polygonConvex, curveConvex, against: stretches(sites, count, closed, Math.max(2, perUnit / 2)), sites, limit };
  memo = { points, curve, closed, shape };
  return shape;
}
