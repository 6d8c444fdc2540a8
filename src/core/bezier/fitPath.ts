import { fitCubic } from './fitCubic';
import { lastIndex, type SampledCurve } from './sampledCurve';

/** Starts a closed curve's cover is also tried from, besides sample 0. */
const CLOSED_STARTS = 4;

/** One fitted cubic and the samples i0 … i1 it stands for. */
export interface Piece {
  readonly i0: number;
  readonly i1: number;
  readonly cubic: Float64Array;
}

/**
 * The fewest cubics within `target` at the samples: from each piece's start, the farthest end that one cubic
 * still fits (doubling, then bisection to a 1/128 of the piece). Where every part of a range that fits also fits,
 * going as far as possible at each step needs the fewest pieces of any cover from that start. A closed curve also
 * starts at the first few ends found: the pieces from a start already tried are reused, so that each such start
 * costs only the pieces where it differs (at most one fewer in all, where the first cover ended on a short piece).
 */
export function fitPath(curve: SampledCurve, target: number, spanSamples: number): Piece[] {
  const end = lastIndex(curve);
  const reach = new Map<number, Piece>();
  let best = greedy(curve, 0, end, target, spanSamples, reach);
  if (curve.closed && best.length > 1) {
    const starts = best.slice(1, 1 + CLOSED_STARTS).map((piece) => piece.i0);
    for (const start of starts) {
      const other = greedy(curve, start, start + end, target, spanSamples, reach);
      if (other.length < best.length) best = other;
    }
  }
  return best;
}

/**
 * The cubics of each span on its own, halved until each fits: the cover curveToBezier never does worse than.
 * Halved level by level, so that it stops (null) once it has `atLeast` pieces or more: it can then only be longer.
 */
export function perSpanPieces(curve: SampledCurve, target: number, spanSamples: number, atLeast = Infinity): Piece[] | null {
  const end = lastIndex(curve);
  let ranges: { i0: number; i1: number; piece: Piece | null }[] = [];
  for (let s = 0; s * spanSamples < end; s++) ranges.push({ i0: s * spanSamples, i1: Math.min(end, (s + 1) * spanSamples), piece: null });
  while (ranges.some((range) => range.piece === null)) {
    const next: typeof ranges = [];
    for (const range of ranges) {
      const { i0, i1 } = range;
      const fit = range.piece === null ? fitCubic(curve, i0, i1, target) : null;
      if (fit === null || fit.error <= target || i1 - i0 <= 1) {
        next.push(fit === null ? range : { i0, i1, piece: { i0, i1, cubic: fit.cubic } });
        continue;
      }
      const middle = Math.floor((i0 + i1) / 2);
      next.push({ i0, i1: middle, piece: null }, { i0: middle, i1, piece: null });
    }
    if (next.length >= atLeast) return null;
    ranges = next;
  }
  return ranges.map((range) => range.piece!);
}

function greedy(curve: SampledCurve, from: number, to: number, target: number, guess: number, reach: Map<number, Piece>): Piece[] {
  const pieces: Piece[] = [];
  const period = curve.closed ? curve.count : Infinity;
  let start = from;
  let length = Math.max(1, guess);
  while (start < to) {
    const key = start % period;
    const known = reach.get(key);
    if (known !== undefined && start + known.i1 - known.i0 < to) {
      pieces.push({ i0: start, i1: start + known.i1 - known.i0, cubic: known.cubic });
      start += known.i1 - known.i0;
      continue;
    }
    const whole = fitCubic(curve, start, to, target);
    if (whole.error <= target) {
      pieces.push({ i0: start, i1: to, cubic: whole.cubic });
      break;
    }
    let ok = start + 1;
    let okFit = fitCubic(curve, start, ok, target);
    let bad = to;
    for (let step = length; start + step < to; step *= 2) {
      const fit = fitCubic(curve, start, start + step, target);
      if (fit.error > target) {
        bad = start + step;
        break;
      }
      ok = start + step;
      okFit = fit;
    }
    const precision = Math.max(1, Math.floor((ok - start) / 128));
    while (bad - ok > precision) {
      const middle = Math.floor((ok + bad) / 2);
      const fit = fitCubic(curve, start, middle, target);
      if (fit.error <= target) {
        ok = middle;
        okFit = fit;
      } else {
        bad = middle;
      }
    }
    const piece = { i0: start, i1: ok, cubic: okFit.cubic };
    pieces.push(piece);
    reach.set(key, piece);
    length = ok - start;
    start = ok;
  }
  return pieces;
}

/** Cubics for i0 … i1 by halving until each fits (the per-span bound, and the repair of a piece the check refused). */
export function bisect(curve: SampledCurve, i0: number, i1: number, target: number, out: Piece[]): void {
  const fit = fitCubic(curve, i0, i1, target);
  if (fit.error <= target || i1 - i0 <= 1) {
    out.push({ i0, i1, cubic: fit.cubic });
    return;
  }
  const middle = Math.floor((i0 + i1) / 2);
  bisect(curve, i0, middle, target, out);
  bisect(curve, middle, i1, target, out);
}
