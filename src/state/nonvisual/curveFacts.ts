import { curvature, turning } from '../../core/index';
import type { CurveSamples } from './curveSamples';

/** A stretch of the curve between two inflections (or an end): samples from..to (past the seam of a closed curve, modulo its count), and which way it turns. */
export interface Arc {
  readonly from: number;
  readonly to: number;
  /** 1 turns left (κ > 0), −1 right, 0 straight. */
  readonly turn: -1 | 0 | 1;
  /** The sample of largest |κ| on the arc, or null when it is straight. */
  readonly peak: number | null;
}

export interface Box {
  readonly minX: number;
  readonly minY: number;
  readonly maxX: number;
  readonly maxY: number;
}

/** What a non-visual reader is told about a curve's shape. */
export interface CurveFacts {
  readonly closed: boolean;
  /** Closed: the curve is convex; open: it turns one way. From the core's turning, as the Properties panel's check. */
  readonly convex: boolean;
  /** Samples where κ changes sign. */
  readonly inflections: readonly number[];
  /** How many inflections every other sample shows: the same count when the sampling has settled it. */
  readonly coarseInflections: number;
  readonly arcs: readonly Arc[];
  readonly box: Box;
  readonly curvature: Float64Array;
}

/** |κ| below this share of the largest |κ| counts as straight: central differences leave noise on straight pieces. */
const FLAT_SHARE = 1e-3;

const signOf = (k: number, flat: number): -1 | 0 | 1 => (!(Math.abs(k) > flat) ? 0 : k > 0 ? 1 : -1);

export function boxOf(points: ArrayLike<number>): Box {
  let [minX, minY, maxX, maxY] = [Infinity, Infinity, -Infinity, -Infinity];
  for (let i = 0; i + 1 < points.length; i += 2) {
    minX = Math.min(minX, points[i]!);
    maxX = Math.max(maxX, points[i]!);
    minY = Math.min(minY, points[i + 1]!);
    maxY = Math.max(maxY, points[i + 1]!);
  }
  return { minX, minY, maxX, maxY };
}

/**
 * The curve's inflections (where the signed curvature changes sign, straight stretches skipped), the arcs between
 * them with the sample of largest curvature on each, its bounding box and whether it is convex.
 */
export function curveFacts(samples: CurveSamples): CurveFacts {
  const { points, closed, count } = samples;
  const kappa = curvature(points, closed);
  const flat = largestOf(kappa) * FLAT_SHARE;
  const shape = count >= 3 ? turning(points, closed) : null;
  const convex = shape !== null && (closed ? shape.convex : shape.oneWay);
  // A convex closed curve has no inflection: what the badge's turning calls convex, κ's noise must not contradict.
  const inflections = closed && convex ? [] : inflectionsOf(kappa, closed, flat);
  const bounds = closed ? inflections : [0, ...inflections, count - 1];
  const arcs: Arc[] = [];
  if (closed && bounds.length < 2) arcs.push(arcOf(kappa, flat, 0, count - 1));
  else for (let j = 0; j + 1 < bounds.length; j++) arcs.push(arcOf(kappa, flat, bounds[j]!, bounds[j + 1]!));
  if (closed && bounds.length >= 2) arcs.push(arcOf(kappa, flat, bounds[bounds.length - 1]!, bounds[0]! + count, count));
  return { closed, convex, inflections, coarseInflections: coarseCount(samples, inflections.length), arcs, box: boxOf(points), curvature: kappa };
}

function largestOf(kappa: Float64Array): number {
  let largest = 0;
  for (const k of kappa) if (Math.abs(k) > largest) largest = Math.abs(k);
  return largest;
}

/** The samples where κ changes sign (|κ| ≤ flat skipped); a closed curve also compares its last sign with its first. */
function inflectionsOf(kappa: Float64Array, closed: boolean, flat: number): number[] {
  const inflections: number[] = [];
  let last: -1 | 1 | 0 = 0;
  let first: -1 | 1 | 0 = 0;
  for (let i = 0; i < kappa.length; i++) {
    const s = signOf(kappa[i]!, flat);
    if (s === 0) continue;
    if (first === 0) first = s;
    if (last !== 0 && s !== last) inflections.push(i);
    last = s;
  }
  if (closed && first !== 0 && last !== first) {
    let i = 0;
    while (signOf(kappa[i]!, flat) === 0) i++;
    inflections.unshift(i);
  }
  return inflections;
}

/**
 * The inflections counted on every other sample. A count that differs from the full one is the sampling's, not
 * the limit's (a curve whose κ changes sign at every finer level, as some C¹ limits do): the reader is told so.
 */
function coarseCount(samples: CurveSamples, full: number): number {
  const { points, closed, count } = samples;
  if (full === 0 || count < 8) return full;
  const kept: number[] = [];
  for (let i = 0; i < count; i += 2) kept.push(points[2 * i]!, points[2 * i + 1]!);
  if (!closed && (count - 1) % 2 !== 0) kept.push(points[2 * count - 2]!, points[2 * count - 1]!);
  const coarse = Float64Array.from(kept);
  const kappa = curvature(coarse, closed);
  return inflectionsOf(kappa, closed, largestOf(kappa) * FLAT_SHARE).length;
}

/** The arc from..to (to may pass the seam of a closed curve of `count` samples: indices are taken modulo it). */
function arcOf(kappa: Float64Array, flat: number, from: number, to: number, count = kappa.length): Arc {
  let peak: number | null = null;
  let best = flat;
  let sum = 0;
  for (let j = from; j <= to; j++) {
    const i = j % count;
    const k = kappa[i]!;
    if (!Number.isFinite(k)) continue;
    sum += k;
    if (Math.abs(k) > best) [best, peak] = [Math.abs(k), i];
  }
  return { from, to, turn: peak === null ? 0 : sum > 0 ? 1 : -1, peak };
}
