import { fitCubic } from './fitCubic';
import { lastIndex, type SampledCurve } from './sampledCurve';

/** One fitted cubic and the samples i0 … i1 it stands for. */
export interface Piece {
  readonly i0: number;
  readonly i1: number;
  readonly cubic: Float64Array;
}

/**
 * The fewest cubics within `target` at the samples: from each piece's start, the farthest end that one cubic
 * still fits (doubling, then bisection to a 1/128 of the piece). Where every part of a range that fits also fits,
 * going as far as possible at each step needs the fewest pieces of any cover. A closed curve also starts at a few
 * offsets and keeps the shortest cover.
 */
export function fitPath(curve: SampledCurve, target: number, spanSamples: number): Piece[] {
  const end = lastIndex(curve);
  let best = greedy(curve, 0, end, target, spanSamples);
  if (curve.closed && best.length > 1) {
    const stride = Math.max(1, Math.floor(curve.count / best.length / 4));
    for (let j = 1; j < 4; j++) {
      const other = greedy(curve, j * stride, j * stride + end, target, spanSamples);
      if (other.length < best.length) best = other;
    }
  }
  return best;
}

/** The cubics of each span on its own, halved until each fits: the cover curveToBezier never does worse than. */
export function perSpanPieces(curve: SampledCurve, target: number, spanSamples: number): Piece[] {
  const end = lastIndex(curve);
  const pieces: Piece[] = [];
  for (let s = 0; s * spanSamples < end; s++) bisect(curve, s * spanSamples, Math.min(end, (s + 1) * spanSamples), target, pieces);
  return pieces;
}

function greedy(curve: SampledCurve, from: number, to: number, target: number, guess: number): Piece[] {
  const pieces: Piece[] = [];
  let start = from;
  let length = Math.max(1, guess);
  while (start < to) {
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
    pieces.push({ i0: start, i1: ok, cubic: okFit.cubic });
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
