import type { AppState, Point } from '../../state/types';
import { setText } from '../draw/domWrites';
import { spokenPoint } from '../editor/handleLabel';
import type { View } from '../view';
import { t } from '../../i18n/catalog';

/** What changed between two point lists, in a sentence; null when nothing did. */
export function pointsChange(before: readonly Point[], after: readonly Point[]): string | null {
  if (before === after) return null;
  if (after.length === before.length) {
    const changed = after.flatMap((p, i) => (p[0] !== before[i]![0] || p[1] !== before[i]![1] ? [i] : []));
    if (changed.length === 0) return null;
    if (changed.length === 1) return t('editor.moved', { n: String(changed[0]! + 1), point: spokenPoint(after[changed[0]!]!) });
    return t('editor.changed', { count: changed.length });
  }
  const same = (a: Point | undefined, b: Point | undefined) => a !== undefined && b !== undefined && a[0] === b[0] && a[1] === b[1];
  let first = 0;
  while (first < Math.min(before.length, after.length) && same(before[first], after[first])) first++;
  const rest = (a: readonly Point[], b: readonly Point[], from: number) => a.slice(from + 1).every((p, i) => same(p, b[from + i]));
  if (after.length === before.length + 1 && rest(after, before, first)) return t('editor.inserted', { n: String(first + 1), point: spokenPoint(after[first]!) });
  if (after.length === before.length - 1 && rest(before, after, first)) return t('editor.removed', { n: String(first + 1) });
  return t('editor.count', { count: after.length });
}

/**
 * Says politely (aria-live) where a point went: after each keyboard move, typed coordinates or paste, and once
 * when a drag ends, never for every step of it.
 */
export function createAnnouncer(parent: HTMLElement): View {
  const region = parent.ownerDocument.createElement('p');
  region.className = 'visually-hidden';
  region.setAttribute('aria-live', 'polite');
  region.setAttribute('role', 'status');
  parent.append(region);
  let spoken: readonly Point[] | null = null;
  return {
    render(state: AppState) {
      const { points } = state.design;
      if (spoken === null) spoken = points;
      if (state.history.gestureStart !== null || points === spoken) return;
      const sentence = pointsChange(spoken, points);
      spoken = points;
      if (sentence !== null) setText(region, sentence);
    },
  };
}
