import { limitExists, type MaskInfo } from '../../core/index';
import { t } from '../../i18n/catalog';
import type { CurveFacts } from '../../state/nonvisual/curveFacts';
import { parameterAt, type CurveSamples } from '../../state/nonvisual/curveSamples';
import { coefficientLabel } from '../format/coefficient';
import { drawnUnjoined, limitKind, supportInterval } from '../format/limitKind';
import { smoothnessText } from '../format/maskInfoRows';
import { localNumber, pairText } from '../format/localNumber';

/** A node of a description walked like a tree: a sentence, and what it is made of. */
export interface TreeNode {
  readonly label: string;
  readonly children: readonly TreeNode[];
}

/** Sample points listed under each arc, at most. */
const POINTS_PER_ARC = 9;

const num = (value: number): string => localNumber(value, 3);
export const pointText = (x: number, y: number): string => pairText(num(x), num(y));
const kappaText = (k: number): string => (Number.isFinite(k) ? num(k) : '—');

/** The curve's shape in words: convex or not (closed), turning one way or both (open). */
export function shapeWord(facts: CurveFacts): string {
  if (facts.closed) return t(facts.convex ? 'nonvisual.curve.convex' : 'nonvisual.curve.notConvex');
  return t(facts.convex ? 'nonvisual.curve.oneWay' : 'nonvisual.curve.bothWays');
}

/** "2 inflections"; where half the samples count otherwise, both counts, as the sampling's and not the curve's. */
export function inflectionsText(facts: CurveFacts): string {
  const count = facts.inflections.length;
  if (facts.coarseInflections === count) return t('nonvisual.curve.inflections', { count });
  return t('nonvisual.curve.inflectionsUnsettled', { count, coarse: String(facts.coarseInflections) });
}

export function curveSummary(facts: CurveFacts): string {
  const { box } = facts;
  return t('nonvisual.curve.summary', {
    closed: t(facts.closed ? 'nonvisual.curve.closed' : 'nonvisual.curve.open'),
    convex: shapeWord(facts),
    inflections: inflectionsText(facts),
    box: t('nonvisual.curve.box', { minX: num(box.minX), maxX: num(box.maxX), minY: num(box.minY), maxY: num(box.maxY) }),
  });
}

/** The readout of sample i: "t = …, γ(t) = (x, y), κ(t) = …". */
export function markerText(samples: CurveSamples, facts: CurveFacts, i: number): string {
  const p = samples.points;
  return t('nonvisual.marker', { t: num(parameterAt(samples, i)), point: pointText(p[2 * i]!, p[2 * i + 1]!), kappa: kappaText(facts.curvature[i]!) });
}

/**
 * The curve as a tree: its summary (closed, convex or not, inflections, bounding box), then its arcs between
 * inflections, each with a few of its sample points. A limit that is not a continuous curve says so and stops there.
 */
export function curveTree(samples: CurveSamples | null, facts: CurveFacts | null, info: MaskInfo | null): TreeNode {
  if (samples === null || facts === null || info === null || !limitExists(info)) return { label: t('nonvisual.curve.none'), children: [] };
  if (drawnUnjoined(info)) return { label: t('nonvisual.curve.unjoined', { count: samples.count }), children: [] };
  const p = samples.points;
  const at = (j: number): number => j % samples.count;
  const point = (j: number): string => pointText(p[2 * at(j)]!, p[2 * at(j) + 1]!);
  // On a closed curve an arc may run through the seam, t = 0: its parameters are given modulo the period.
  const tOf = (j: number): string => num(parameterAt(samples, at(j)));
  const arcs = facts.arcs.map((arc, n): TreeNode => {
    const turn = t(arc.turn > 0 ? 'nonvisual.arc.left' : arc.turn < 0 ? 'nonvisual.arc.right' : 'nonvisual.arc.straight');
    const base = t('nonvisual.arc', { n: n + 1, total: facts.arcs.length, from: tOf(arc.from), to: tOf(arc.to), turn, start: point(arc.from), end: point(arc.to) });
    const label = arc.peak === null ? base : t('nonvisual.arc.peak', { arc: base, kappa: kappaText(facts.curvature[arc.peak]!), t: tOf(arc.peak) });
    const length = arc.to - arc.from;
    const shown = Math.min(POINTS_PER_ARC, length + 1);
    const children = Array.from({ length: shown }, (_, m): TreeNode => {
      const j = arc.from + (shown === 1 ? 0 : Math.round((m * length) / (shown - 1)));
      return { label: t('nonvisual.point', { t: tOf(j), point: point(j), kappa: kappaText(facts.curvature[at(j)]!) }), children: [] };
    });
    return { label, children };
  });
  return { label: curveSummary(facts), children: arcs };
}

/** Where y is largest and least, with its x. */
function extremes(x: ArrayLike<number>, y: ArrayLike<number>): { max: number; maxAt: number; min: number; minAt: number } {
  let [max, maxAt, min, minAt] = [-Infinity, 0, Infinity, 0];
  for (let i = 0; i < y.length; i++) {
    if (y[i]! > max) [max, maxAt] = [y[i]!, x[i]!];
    if (y[i]! < min) [min, minAt] = [y[i]!, x[i]!];
  }
  return { max, maxAt, min, minAt };
}

/** φ's smoothness as the Properties panel says it; "continuity not shown" where the test did not decide. */
export function smoothnessWords(info: MaskInfo): string {
  return limitKind(info) === 'unknown' ? t('nonvisual.phi.continuityUnknown') : smoothnessText(info.smoothness);
}

/** Whether every sample of φ is ≥ 0. */
export function phiNonNegative(y: ArrayLike<number>): boolean {
  for (let i = 0; i < y.length; i++) if (y[i]! < 0) return false;
  return true;
}

/** φ as a tree: a summary, then its support, maximum, smoothness and sign. */
export function phiTree(x: ArrayLike<number> | null, y: ArrayLike<number> | null, info: MaskInfo | null): TreeNode {
  if (x === null || y === null || info === null || y.length < 2 || !limitExists(info)) return { label: t('nonvisual.phi.none'), children: [] };
  const [first, last] = supportInterval(info).map(num) as [string, string];
  const { max, maxAt, min, minAt } = extremes(x, y);
  const smoothness = smoothnessWords(info);
  const positive = phiNonNegative(y);
  const sign = t(positive ? 'nonvisual.phi.nonNegative' : 'nonvisual.phi.negative');
  const leaf = (label: string): TreeNode => ({ label, children: [] });
  return {
    label: t('nonvisual.phi.summary', { first, last, max: num(max), smoothness, sign }),
    children: [
      leaf(t('nonvisual.phi.support', { first, last })),
      leaf(t('nonvisual.phi.maximum', { max: num(max), x: num(maxAt) })),
      leaf(t('nonvisual.phi.smoothness', { smoothness })),
      leaf(positive ? t('nonvisual.phi.signNonNegative') : t('nonvisual.phi.signNegative', { min: num(min), x: num(minAt) })),
    ],
  };
}

/** The mask as a tree: a summary, then each coefficient as its exact fraction (4 digits where it is not a simple one). */
export function maskTree(mask: ArrayLike<number> | null, dilation: number, sum: number): TreeNode {
  if (mask === null || mask.length === 0) return { label: t('nonvisual.mask.none'), children: [] };
  return {
    label: t('nonvisual.mask.summary', { count: mask.length, M: String(dilation), sum: coefficientLabel(sum) }),
    children: Array.from(mask, (value, k) => ({ label: t('nonvisual.mask.coefficient', { k: String(k), value: coefficientLabel(value) }), children: [] })),
  };
}
