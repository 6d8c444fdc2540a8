import type { MaskInfo } from '../../core/index';
import type { ShapeCheck } from '../../worker/jobs/operatorShape';
import { limitKind } from './limitKind';
import { formatNumber } from '../../text/number';

/** What the app can say about a shape property: a theorem covers it, or it was computed for this design, or neither. */
export type Outcome = 'proven' | 'kept' | 'lost' | 'not-proven';

export interface Verdict {
  readonly outcome: Outcome;
  /** Starts with the outcome in words: "proven", "kept here", "lost here" or "not proven". */
  readonly text: string;
}

/** S f's shape, computed for one f: the monotonicity (Δ) and convexity (Δ²) checks of the operator job. */
export interface OperatorCheck {
  /** The test function as the user knows it, e.g. "the monotone ramp" or "f(x) = sin(x)". */
  readonly f: string;
  readonly monotone: ShapeCheck;
  readonly convex: ShapeCheck;
}

/** The curve's convexity for the current polygon (closed: convex; open: turning one way). */
export interface CurveCheck {
  readonly closed: boolean;
  readonly polygonConvex: boolean;
  readonly curveConvex: boolean;
  /** How many places the curve turns against the polygon (0 when kept). */
  readonly against: number;
}

const WORDS: Record<Outcome, string> = { proven: 'proven', kept: 'kept here', lost: 'lost here', 'not-proven': 'not proven' };

/** Why total positivity (φ a ripplet, so the basis is variation diminishing) holds or not, without its trailing stop. */
const tpReason = (info: MaskInfo): string => info.totalPositivity.reason.replace(/\.$/, '');

/** Whether x = Σ (k + L/2) φ(x − k): the symbol has r ≥ 2 factors and the mask is symmetric (Pitolli (5), (27)). */
const reproducesX = (info: MaskInfo): boolean => info.reproductionDegree >= 1;

/** Why no theorem covers S f here, in words. */
function operatorGap(info: MaskInfo): string {
  const gaps: string[] = [];
  if (!info.totalPositivity.proven) gaps.push(`total positivity is not proven (${tpReason(info)})`);
  if (!reproducesX(info)) {
    gaps.push(info.factors < 2
      ? `S f reproduces only constants: r = ${info.factors} < 2 factors, so x = Σ (k + L/2) φ(x − k) fails (in Pitolli's family it needs N ≥ 5 − M)`
      : 'the mask is not symmetric, so x = Σ (k + L/2) φ(x − k) fails');
  }
  return gaps.join(', and ');
}

/** A count of sign changes as shown: a number only when it is a property of S f, not of the grid. */
export function countText(check: ShapeCheck): string {
  return check.operator.stable ? String(check.operator.count) : 'more on every finer grid';
}

const intervalText = (lost: ShapeCheck['lost']): string => {
  const shown = lost.slice(0, 3).map(([a, b]) => (Math.abs(b - a) < 0.05 ? `x ≈ ${formatNumber(a, 2)}` : `[${formatNumber(a, 2)}, ${formatNumber(b, 2)}]`));
  return `${shown.join(', ')}${lost.length > 3 ? ` and ${lost.length - 3} more` : ''}`;
};

function lostText(name: string, check: ShapeCheck, what: string): string {
  const counts = check.operator.stable ? ` (Δ${what === 'convexity' ? '²' : ''} changes sign ${check.operator.count} times, the samples ${check.samples})` : ', at more places on every finer grid';
  return `S f loses the ${what} of the samples ${name} near ${intervalText(check.lost)}${counts}`;
}

/**
 * Whether S f keeps monotonicity and convexity. Proven where Pitolli §1 applies: φ is a ripplet (a paper proves it
 * totally positive) and reproduces x (5), so S f is shape preserving ([7]). Elsewhere the computed check for the
 * current f decides "kept here" or "lost here" (with where); without one, "not proven".
 */
export function operatorVerdict(info: MaskInfo, check: OperatorCheck | null): Verdict {
  if (info.totalPositivity.proven && reproducesX(info)) {
    return {
      outcome: 'proven',
      text: `${WORDS.proven}: ${tpReason(info)}, and x = Σ (k + L/2) φ(x − k) with r = ${info.factors} ≥ 2 factors, so S f keeps monotonicity and convexity (Pitolli §1, (5)–(6) and (28))`,
    };
  }
  const gap = operatorGap(info);
  if (check === null) return { outcome: 'not-proven', text: `${WORDS['not-proven']}: ${gap}; Function mode tests it for an f` };
  const lost = [check.monotone, check.convex].filter((c) => c.outcome === 'lost');
  if (lost.length === 0) {
    return { outcome: 'kept', text: `${WORDS.kept} for ${check.f}: S f keeps its monotonicity and convexity, but no theorem covers every f (${gap})` };
  }
  const parts = [];
  if (check.monotone.outcome === 'lost') parts.push(lostText(`of ${check.f}`, check.monotone, 'monotonicity'));
  if (check.convex.outcome === 'lost') parts.push(lostText(`of ${check.f}`, check.convex, 'convexity'));
  return { outcome: 'lost', text: `${WORDS.lost}: ${parts.join('; ')} (marked on the chart); ${gap}` };
}

/**
 * Whether a convex control polygon gives a convex curve. Proven where φ is a continuous ripplet (Pitolli §1);
 * elsewhere computed for the current polygon, which tests it only when it is convex (or, open, turns one way).
 */
export function curveVerdict(info: MaskInfo, check: CurveCheck | null): Verdict {
  const continuous = limitKind(info) === 'continuous';
  if (info.totalPositivity.proven && continuous) {
    return { outcome: 'proven', text: `${WORDS.proven}: ${tpReason(info)}, and φ is continuous, so a convex control polygon gives a convex curve (Pitolli §1)` };
  }
  if (!continuous) {
    const kind = limitKind(info);
    const what = kind === 'unbounded'
      ? 'φ is not bounded, so there is no limit curve'
      : kind === 'unknown' ? 'the continuity of φ is not shown, so neither is a convex curve' : 'φ is not continuous, so the limit is not a curve (its pieces are drawn unjoined)';
    return { outcome: 'not-proven', text: `${WORDS['not-proven']}: ${what}` };
  }
  const gap = `total positivity is not proven (${tpReason(info)})`;
  const [shape, not] = check?.closed === false ? ['turns one way', 'does not'] : ['is convex', 'is not'];
  const same = check?.closed === false ? 'so does the curve' : 'so is the curve';
  if (check === null || !check.polygonConvex) {
    return { outcome: 'not-proven', text: `${WORDS['not-proven']}: ${gap}; this polygon is not ${check?.closed === false ? 'turning one way' : 'convex'}, so it does not test it` };
  }
  if (check.curveConvex) return { outcome: 'kept', text: `${WORDS.kept}: this polygon ${shape} and ${same}, but no theorem covers every polygon (${gap})` };
  const where = check.against > 0 ? `: it turns the other way along ${check.against} stretch${check.against === 1 ? '' : 'es'} (marked on the curve)` : '';
  return { outcome: 'lost', text: `${WORDS.lost}: the polygon ${shape} but the curve ${not}${where}; ${gap}` };
}

/** How often a line crosses the control polygon and the curve (the Line tool). */
export interface CrossingCheck {
  readonly polygon: number;
  readonly curve: number;
}

/**
 * Whether the curve crosses a line no more often than its polygon (variation diminishing). Proven where φ is a
 * continuous ripplet (a paper proves the basis totally positive, Pitolli §1); elsewhere only this line is counted.
 */
export function crossingVerdict(info: MaskInfo, check: CrossingCheck): Verdict {
  if (info.totalPositivity.proven && limitKind(info) === 'continuous') {
    return { outcome: 'proven', text: `${WORDS.proven}: ${tpReason(info)}, so the curve never crosses a line more often than its polygon: the variation diminishing property (Pitolli §1)` };
  }
  const gap = info.totalPositivity.proven ? 'φ is not continuous, so no theorem covers the curve' : `total positivity is not proven (${tpReason(info)}), so the variation diminishing property is not either`;
  if (check.curve <= check.polygon) return { outcome: 'kept', text: `${WORDS.kept}: this line crosses the curve no more often than the polygon, but ${gap}` };
  return { outcome: 'lost', text: `${WORDS.lost}: this line crosses the curve more often than the polygon; ${gap}` };
}
