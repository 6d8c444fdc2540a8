import { EXTRA_NAMES, extraKey, type LinkExtras } from '../link/extras';
import { formatLink, parseLink } from '../link/link';
import { linkOpening } from '../link/open';
import type { Action, AppState } from '../types';
import { splitViewOptions } from '../viewOptions';
import { t } from '../../i18n/catalog';

/** The link keys a step's state may not hold: the lesson's own, which say where in a lesson one is. */
const LESSON_KEYS: readonly string[] = ['lesson', 'step'];

const keyOf = (part: string): string => part.slice(0, part.includes('=') ? part.indexOf('=') : part.length).trim();

/** What is wrong with a step's state (a share link without '#'), or null; the link parser's own words. */
export function stepStateError(text: string): string | null {
  const split = splitViewOptions(text);
  if (split.error !== null) return split.error;
  if (split.view.embed) return t('refuse.step.embed');
  const stray = text.split('&').map(keyOf).find((key) => LESSON_KEYS.includes(key));
  if (stray !== undefined) return t('refuse.step.lessonKey', { key: stray });
  const link = parseLink(split.rest === '' ? '#' : split.rest);
  return link.ok ? null : link.error;
}

/** The state shown now as a step records it: the whole link of what is shown, Present included, the lesson's keys left out. */
export function recordStepState(state: AppState): string {
  const extras: Record<string, unknown> = {};
  for (const name of EXTRA_NAMES) {
    if (LESSON_KEYS.includes(name)) continue;
    const value = extraKey(name).current(state);
    if (value !== undefined) extras[name] = value;
  }
  const link = formatLink(state.design, extras as LinkExtras).replace(/^#/, '');
  return state.view.present ? `${link}&present=1` : link;
}

/**
 * The actions that open a step's state: the design as one loadDesign (one undo step), then every view key, as a
 * link opens them, and Present on when the step says so; the lesson's own keys are left alone. An unreadable state opens nothing.
 */
export function stepOpening(text: string, state: AppState): { readonly actions: readonly Action[]; readonly warnings: readonly string[]; readonly error?: string } {
  const split = splitViewOptions(text);
  const link = parseLink(split.rest === '' ? '#' : split.rest);
  if (!link.ok) return { actions: [], warnings: [], error: link.error };
  const opening = linkOpening(link, state, { loadDesign: true });
  const actions = opening.actions.filter((action) => !action.type.startsWith('course/'));
  // present=1 turns Present on; a step without it leaves the mode as it is, so that a lecturer projecting keeps projecting.
  const present: Action[] = split.view.present ? [{ type: 'view/set', view: { present: true } }] : [];
  return { actions: [...actions, ...present], warnings: opening.warnings };
}
