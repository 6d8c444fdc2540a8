import { pointCountError } from '../design';
import { schemeError } from '../params';
import type { Action, Design, Scheme } from '../types';
import { compareDesign, primaryDesign } from './side';
import { rightEditor } from './state';
import { t } from '../../i18n/catalog';

/** What a design action gives, as the reducer takes it: the new design (perhaps with a remark), or why it was refused. */
export type Outcome = { readonly design: Design; readonly info?: string } | { readonly error: string };

/** Why the compare scheme cannot draw `count` points, open or closed; null when it can or there is none. */
export function compareCountError(design: Design, count: number, closed: boolean): string | null {
  if (design.compare === undefined) return null;
  const error = pointCountError(design.compare, count, closed);
  return error === null ? null : rightEditor(error);
}

/** setCompare: side by side on with `scheme` beside the design's own, or off (null). */
export function setCompare(design: Design, scheme: Scheme | null): Outcome {
  if (scheme === null) return { design: primaryDesign(design) };
  const error = schemeError(scheme) ?? pointCountError(scheme, design.points.length, design.closed);
  return error === null ? { design: { ...design, compare: scheme } } : { error: rightEditor(error) };
}

type SideAction = Extract<Action, { readonly side?: unknown }>;

/** Whether a scheme action is for the second editor. */
export function isCompareSide(action: Action): action is SideAction & { readonly side: 'compare' } {
  return 'side' in action && action.side === 'compare';
}

/**
 * A scheme action of the second editor: the same rules as the first editor's (`outcome`), applied to the compare
 * scheme on the shared polygon, and the result put back as the design's compare scheme.
 */
export function compareSideOutcome(design: Design, action: SideAction, outcome: (design: Design, action: Action) => Outcome | null): Outcome | null {
  const side = compareDesign(design);
  if (side === null) return { error: t('refuse.compare.off') };
  const result = outcome(side, { ...action, side: 'primary' });
  if (result === null) return null;
  if ('error' in result) return { error: rightEditor(result.error) };
  const next = { ...design, compare: result.design.scheme };
  return result.info === undefined ? { design: next } : { design: next, info: rightEditor(result.info) };
}
