import { defaultDesign } from '../defaults';
import { designsEqual } from '../design';
import { clause, sentence } from '../messages';
import { isSaved, keepCopy } from '../savedDesigns';
import type { KeyValueStorage } from '../storage';
import type { Design, Notice } from '../types';
import { t } from '../../i18n/catalog';

/** The name a design replaced by a link or a file opened in a running tab is kept under (or 'Before link 2', …), in the page's language. */
export const replacedName = (): string => t('change.beforeLink');

/**
 * A link opened in a running tab (or a file) replaces the design on screen, and the autosave would then write over the only
 * stored copy of it: it is first kept in Saved designs, unless nothing would be lost (the same design, the default
 * one, or one already saved under some name). The notice says where it went, or that it could not be kept.
 */
export function keepReplacedDesign(
  storage: KeyValueStorage | null,
  current: Design,
  incoming: Design,
  { opened = t('change.theLink'), name = replacedName() }: { readonly opened?: string; readonly name?: string } = {},
): { readonly kind: Notice['kind']; readonly text: string } | null {
  if (designsEqual(current, incoming) || designsEqual(current, defaultDesign)) return null;
  const check = isSaved(storage, current);
  const told = check.setAside.map(sentence);
  if (check.saved) return told.length === 0 ? null : { kind: 'warning', text: told.join(' ') };
  const kept = keepCopy(storage, name, current);
  if (kept.ok) {
    return { kind: told.length === 0 ? 'info' : 'warning', text: [t('change.kept', { opened, name: kept.name }), ...told].join(' ') };
  }
  return {
    kind: 'warning',
    text: [t('change.notKept', { opened, error: clause(kept.error) }), ...told].join(' '),
  };
}
