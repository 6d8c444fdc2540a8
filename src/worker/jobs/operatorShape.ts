import { differences, phaseGrowth, signChanges, type Mask, type Samples } from '../../core/index';
import { MAX_SHAPE_INTERVALS } from '../../core/budgets';

/** A sign-change count of S f and whether it is a property of S f: the same on the grid one level coarser. */
export interface StableCount {
  readonly count: number;
  /** false: the count grows as the grid refines (S f turns at every M-adic point), so no number means anything. */
  readonly stable: boolean;
}

/** Whether S f kept the monotonicity (Δ) or convexity (Δ²) of the samples it was built from, and where it did not. */
export interface ShapeCheck {
  readonly samples: number;
  readonly operator: StableCount;
  readonly outcome: 'kept' | 'lost';
  /** Intervals [x0, x1] of [a, b] where S f turns against the samples; empty when kept. */
  readonly lost: readonly (readonly [number, number])[];
}

export interface OperatorShape {
  /** The bound on the rounding error of each value of S f: differences below 2^r times it are zeros. */
  readonly tolerance: number;
  readonly monotone: ShapeCheck;
  readonly convex: ShapeCheck;
}

const EPSILON = 2 ** -52;

/**
 * A bound on the rounding error of (S f)(i/M^J): the subdivision (23) takes J steps that sum at most K + 1 terms,
 * each growing the data by at most A = max_r Σ_k |a_(Mk+r)| (1 for a positive mask), and the limit stencil sums
 * L + 1 values of φ. Four times the first-order bound, so that no rounding is ever counted as a turn.
 */
export function roundingBound(mask: Mask, level: number, fMax: number, phiAbsSum: number): number {
  const growth = phaseGrowth(mask);
  return 4 * (mask.coefficients.length + 1) * (level + 1) * EPSILON * fMax * Math.max(1, growth) ** level * Math.max(1, phiAbsSum);
}

/** The values on the grid one level coarser: the samples whose x is a multiple of 1/M^(J−1). */
function coarser(values: Samples, M: number, level: number): Float64Array {
  if (level === 0) return values.y;
  const grid = M ** (level - 1);
  const kept: number[] = [];
  values.x.forEach((x, i) => {
    if (Math.abs(x * grid - Math.round(x * grid)) < 1e-9) kept.push(values.y[i]!);
  });
  return Float64Array.from(kept);
}

/** Merges sorted x positions closer than `gap` into intervals, at most MAX_SHAPE_INTERVALS of them (the widest). */
function intervals(xs: readonly number[], gap: number): [number, number][] {
  const out: [number, number][] = [];
  for (const x of xs) {
    const last = out[out.length - 1];
    if (last !== undefined && x - last[1] <= gap) last[1] = x;
    else out.push([x, x]);
  }
  if (out.length <= MAX_SHAPE_INTERVALS) return out;
  return out.sort((p, q) => q[1] - q[0] - (p[1] - p[0])).slice(0, MAX_SHAPE_INTERVALS).sort((p, q) => p[0] - q[0]);
}

/** The sizes below which a difference of S f (`tolerance`) and of the samples (`sampleTolerance`) counts as zero. */
interface Tolerances {
  readonly tolerance: number;
  readonly sampleTolerance: number;
}

/**
 * Where the r-th difference of S f has the opposite sign to that of the samples around the same x (Δ: the sample
 * step across x; Δ²: the sample second difference centred nearest x), both beyond their rounding tolerances.
 */
function againstSamples(order: 1 | 2, values: Samples, samples: Samples, { tolerance, sampleTolerance }: Tolerances): number[] {
  const d = differences(values.y, order);
  const s = differences(samples.y, order);
  const sites: number[] = [];
  for (let i = 0; i < d.length; i++) {
    if (Math.abs(d[i]!) <= tolerance) continue;
    // The x in the middle of the stencil of d[i].
    const x = (values.x[i]! + values.x[i + order]!) / 2;
    // The sample stencil there: Δ over [ξ_k, ξ_(k+1)] ∋ x, or Δ² centred at the nearest ξ_k.
    const k = order === 1 ? nodeBelow(samples.x, x) : nodeBelow(samples.x, x + 0.5) - 1;
    const reference = s[k];
    if (reference === undefined || Math.abs(reference) <= sampleTolerance) continue;
    if (Math.sign(reference) !== Math.sign(d[i]!)) sites.push(x);
  }
  return sites;
}

/** The index k of the last node ξ_k ≤ x (nodes are sorted), −1 when x is below all of them. */
function nodeBelow(nodes: Float64Array, x: number): number {
  let k = -1;
  while (k + 1 < nodes.length && nodes[k + 1]! <= x) k++;
  return k;
}

/** S f at x = i/M^`level` (`values`), the samples f(ξ_k) it was built from, and Σ |φ(k)|, which bounds its rounding. */
export interface OperatorSamples {
  readonly level: number;
  readonly values: Samples;
  readonly samples: Samples;
  readonly phiAbsSum: number;
}

/**
 * Whether S f, sampled at x = i/M^J, keeps the shape of the samples f(ξ_k) it is built from (all the nodes whose
 * φ(x − k) reaches [a, b]): variation diminishing means S f's differences change sign no more often than the
 * samples'. Differences within the rounding bound count as zero; a count that changes with the grid is not stable.
 */
export function operatorShape(mask: Mask, { level, values, samples, phiAbsSum }: OperatorSamples): OperatorShape {
  let fMax = 0;
  for (const v of samples.y) fMax = Math.max(fMax, Math.abs(v));
  const tolerance = roundingBound(mask, level, fMax, phiAbsSum);
  const sampleTolerance = 8 * EPSILON * fMax;
  const coarse = coarser(values, mask.dilation, level);
  const check = (order: 1 | 2): ShapeCheck => {
    const zero = 2 ** order * tolerance;
    const count = signChanges(differences(values.y, order), zero);
    const coarseCount = signChanges(differences(coarse, order), zero);
    const sampleCount = signChanges(differences(samples.y, order), 2 ** order * sampleTolerance);
    const outcome = count > sampleCount ? 'lost' : 'kept';
    const spacing = values.x.length > 1 ? values.x[1]! - values.x[0]! : 1;
    let sites = outcome === 'lost' ? againstSamples(order, values, samples, { tolerance: zero, sampleTolerance: 2 ** order * sampleTolerance }) : [];
    // Every turn of S f was displaced, none reversed: mark where S f turns, which is where it differs.
    if (outcome === 'lost' && sites.length === 0) sites = turns(values, order, zero);
    return { samples: sampleCount, operator: { count, stable: count === coarseCount }, outcome, lost: intervals(sites, Math.max(0.5, 2 * spacing)) };
  };
  return { tolerance, monotone: check(1), convex: check(2) };
}

/** The x positions where the r-th difference changes sign (beyond the tolerance). */
function turns(values: Samples, order: 1 | 2, tolerance: number): number[] {
  const d = differences(values.y, order);
  const sites: number[] = [];
  let last = 0;
  for (let i = 0; i < d.length; i++) {
    if (Math.abs(d[i]!) <= tolerance) continue;
    const sign = Math.sign(d[i]!);
    if (last !== 0 && sign !== last) sites.push(values.x[i]!);
    last = sign;
  }
  return sites;
}
