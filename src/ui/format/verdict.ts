import type { MaskInfo } from '../../core/index';
import type { ShapeCheck } from '../../worker/jobs/operatorShape';
import { limitKind } from './limitKind';
import { t } from '../../i18n/catalog';
import { tpReasonText } from './reasons';
import { intervalText as interval, localNumber, numberList } from './localNumber';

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

const word = (outcome: Outcome): string => t(`verdict.word.${outcome}`);

/** Why total positivity (φ a ripplet, so the basis is variation diminishing) holds or not, without its trailing stop. */
const tpReason = (info: MaskInfo): string => tpReasonText(info.totalPositivity).replace(/\.$/, '');

/** Whether x = Σ (k + L/2) φ(x − k): the symbol has r ≥ 2 factors and the mask is symmetric (Pitolli (5), (27)). */
const reproducesX = (info: MaskInfo): boolean => info.reproductionDegree >= 1;

/** Why no theorem covers S f here, in words. */
function operatorGap(info: MaskInfo): string {
  const gaps: string[] = [];
  if (!info.totalPositivity.proven) gaps.push(t('verdict.tpNotProven', { reason: tpReason(info) }));
  if (!reproducesX(info)) {
    gaps.push(info.factors < 2
      ? t('verdict.onlyConstants', { r: String(info.factors) })
      : t('verdict.notSymmetric'));
  }
  return gaps.join(t('verdict.andJoin'));
}

/** A count of sign changes as shown: a number only when it is a property of S f, not of the grid. */
export function countText(check: ShapeCheck): string {
  return check.operator.stable ? String(check.operator.count) : t('verdict.moreOnFiner');
}

const intervalText = (lost: ShapeCheck['lost']): string => {
  const shown = lost.slice(0, 3).map(([a, b]) => (Math.abs(b - a) < 0.05 ? t('verdict.near', { x: localNumber(a, 2) }) : interval(localNumber(a, 2), localNumber(b, 2))));
  return `${numberList(shown)}${lost.length > 3 ? t('verdict.andMore', { count: lost.length - 3 }) : ''}`;
};

function lostText(name: string, check: ShapeCheck, what: string): string {
  const counts = check.operator.stable ? t('verdict.signChanges', { order: what === 'convexity' ? '²' : '', count: check.operator.count, samples: String(check.samples) }) : t('verdict.morePlaces');
  return t('verdict.loses', { what: t(what === 'convexity' ? 'verdict.convexity' : 'verdict.monotonicity'), name, where: intervalText(check.lost), counts });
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
      text: t('verdict.operatorProven', { word: word('proven'), reason: tpReason(info), r: String(info.factors) }),
    };
  }
  const gap = operatorGap(info);
  if (check === null) return { outcome: 'not-proven', text: t('verdict.operatorNotProven', { word: word('not-proven'), gap }) };
  const lost = [check.monotone, check.convex].filter((c) => c.outcome === 'lost');
  if (lost.length === 0) {
    return { outcome: 'kept', text: t('verdict.operatorKept', { word: word('kept'), f: check.f, gap }) };
  }
  const parts = [];
  if (check.monotone.outcome === 'lost') parts.push(lostText(t('verdict.ofF', { f: check.f }), check.monotone, 'monotonicity'));
  if (check.convex.outcome === 'lost') parts.push(lostText(t('verdict.ofF', { f: check.f }), check.convex, 'convexity'));
  return { outcome: 'lost', text: t('verdict.operatorLost', { word: word('lost'), parts: parts.join('; '), gap }) };
}

/**
 * Whether a convex control polygon gives a convex curve. Proven where φ is a continuous ripplet (Pitolli §1);
 * elsewhere computed for the current polygon, which tests it only when it is convex (or, open, turns one way).
 */
export function curveVerdict(info: MaskInfo, check: CurveCheck | null): Verdict {
  const continuous = limitKind(info) === 'continuous';
  if (info.totalPositivity.proven && continuous) {
    return { outcome: 'proven', text: t('verdict.curveProven', { word: word('proven'), reason: tpReason(info) }) };
  }
  if (!continuous) {
    const kind = limitKind(info);
    const what = kind === 'unbounded'
      ? t('verdict.unbounded')
      : kind === 'unknown' ? t('verdict.unknown') : t('verdict.discontinuous');
    return { outcome: 'not-proven', text: t('verdict.notProvenWhat', { word: word('not-proven'), what }) };
  }
  const gap = t('verdict.tpNotProven', { reason: tpReason(info) });
  const [shape, not] = check?.closed === false ? [t('verdict.turnsOneWay'), t('verdict.doesNot')] : [t('verdict.isConvex'), t('verdict.isNot')];
  const same = check?.closed === false ? t('verdict.soDoes') : t('verdict.soIs');
  if (check === null || !check.polygonConvex) {
    return { outcome: 'not-proven', text: t('verdict.curveUntested', { word: word('not-proven'), gap, shape: t(check?.closed === false ? 'verdict.turningOneWay' : 'verdict.convex') }) };
  }
  if (check.curveConvex) return { outcome: 'kept', text: t('verdict.curveKept', { word: word('kept'), shape, same, gap }) };
  const where = check.against > 0 ? t('verdict.against', { count: check.against }) : '';
  return { outcome: 'lost', text: t('verdict.curveLost', { word: word('lost'), shape, not, where, gap }) };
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
    return { outcome: 'proven', text: t('verdict.crossingProven', { word: word('proven'), reason: tpReason(info) }) };
  }
  const gap = info.totalPositivity.proven ? t('verdict.crossingDiscontinuous') : t('verdict.crossingTp', { reason: tpReason(info) });
  if (check.curve <= check.polygon) return { outcome: 'kept', text: t('verdict.crossingKept', { word: word('kept'), gap }) };
  return { outcome: 'lost', text: t('verdict.crossingLost', { word: word('lost'), gap }) };
}
