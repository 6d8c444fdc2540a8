import { limitExists } from '../../core/index';
import { t } from '../../i18n/catalog';
import { curveFacts } from '../../state/nonvisual/curveFacts';
import { curveSamples } from '../../state/nonvisual/curveSamples';
import type { Design, Scheme } from '../../state/types';
import type { FrameResult } from '../../worker/protocol';
import { drawnUnjoined } from '../format/limitKind';
import { schemeName, schemeParamsText } from '../format/scheme';
import { inflectionsText, phiNonNegative, shapeWord, smoothnessWords } from './describe';
import { localNumber } from '../format/localNumber';

/** What the live description compares: the design, and what its frame says about the curve and φ. */
export interface Summary {
  readonly design: Design;
  /** Null when the limit is not a continuous curve. */
  readonly curve: { readonly convex: boolean; readonly shape: string; readonly inflections: string } | null;
  readonly phi: string | null;
  readonly smoothness: string;
}

/** The summary of a design and its own frame. */
export function summaryOf(design: Design, frame: FrameResult): Summary {
  const samples = curveSamples(design, frame);
  const continuous = limitExists(frame.info) && !drawnUnjoined(frame.info);
  const facts = samples !== null && continuous ? curveFacts(samples) : null;
  return {
    design,
    curve: facts === null ? null : { convex: facts.convex, shape: shapeWord(facts), inflections: inflectionsText(facts) },
    phi: frame.phi.y.length < 2 || !limitExists(frame.info) ? null : t(phiNonNegative(frame.phi.y) ? 'nonvisual.phi.nonNegative' : 'nonvisual.phi.negative'),
    smoothness: smoothnessWords(frame.info),
  };
}

/** The numeric parameters that differ between two schemes of one family, as "h 0.5 to 0.75". */
function paramChanges(before: Scheme, after: Scheme): string[] {
  const a = before as unknown as Record<string, unknown>;
  const b = after as unknown as Record<string, unknown>;
  return Object.keys(b).flatMap((key) => {
    const [from, to] = [a[key], b[key]];
    return typeof from === 'number' && typeof to === 'number' && from !== to ? [t('nonvisual.live.param', { name: key, from: localNumber(from), to: localNumber(to) })] : [];
  });
}

/** What the edit was, in words: the parameters that moved, a new scheme, a new mask, the polygon. */
export function changeText(before: Design, after: Design): string {
  if (before.scheme.family !== after.scheme.family) return t('nonvisual.live.scheme', { scheme: `${schemeName(after.scheme)}, ${schemeParamsText(after.scheme)}` });
  if (before.scheme !== after.scheme) {
    const params = paramChanges(before.scheme, after.scheme);
    if (params.length > 0) return params.join(', ');
    if (JSON.stringify(before.scheme) !== JSON.stringify(after.scheme)) return t('nonvisual.live.mask');
  }
  if (before.closed !== after.closed) return t(after.closed ? 'nonvisual.curve.closed' : 'nonvisual.curve.open');
  if (before.points !== after.points) return t('nonvisual.live.points');
  return t('nonvisual.live.design');
}

/**
 * The sentence after an edit: what changed, then the curve's shape (still or now convex, its inflections), φ's sign
 * and smoothness: "h 0.5 to 0.75: curve still convex, 2 inflections; φ ≥ 0; C¹". Null when the design is the same.
 */
export function changeSentence(before: Summary, after: Summary): string | null {
  if (before.design === after.design) return null;
  const parts: string[] = [];
  if (after.curve === null) parts.push(t('nonvisual.live.noCurve'));
  else {
    const same = before.curve !== null && before.curve.convex === after.curve.convex;
    parts.push(t(same ? 'nonvisual.live.still' : 'nonvisual.live.now', { shape: after.curve.shape, inflections: after.curve.inflections }));
  }
  if (after.phi !== null) parts.push(after.phi);
  parts.push(after.smoothness);
  return t('nonvisual.live.sentence', { change: changeText(before.design, after.design), parts: parts.join('; ') });
}
