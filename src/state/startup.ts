import { readLastDesign } from './autosave';
import { defaultDesign } from './defaults';
import { designsEqual } from './design';
import { parseLink } from './link/link';
import { type LinkExtras } from './link/extras';
import { clause, sentence } from './messages';
import { keepCopy } from './savedDesigns';
import type { KeyValueStorage } from './storage';
import type { Design, Notice } from './types';
import { t } from '../i18n/catalog';

/** The design the app opens with, and what to tell the user about how it was chosen. */
export interface Startup {
  readonly design: Design;
  /** The view-only keys of the link the app opened with, if it opened one. */
  readonly extras?: LinkExtras;
  readonly notice?: { readonly kind: Notice['kind']; readonly text: string };
  /** Whether the design came from a link (then no other tab's design is offered). */
  readonly fromLink: boolean;
  /** When the design was last edited, as far as storage knows (now for a link or the default). */
  readonly editedAt: number;
}

/**
 * A valid share link wins over the shared last design; that design, if different, is first kept as a saved
 * design so that editing the link's design cannot overwrite it. An invalid link says why and falls back to the
 * last design or the default. A damaged last design is set aside, never overwritten.
 */
export function startupDesign(hash: string, storage: KeyValueStorage | null, now = Date.now()): Startup {
  const saved = readLastDesign(storage, now);
  const last = saved.ok ? saved.record : null;
  const damaged = saved.ok && saved.warning !== undefined ? ` (${saved.warning})` : '';
  if (hash.trim().replace(/^#/, '').trim() !== '') {
    const link = parseLink(hash);
    if (link.ok) {
      const opened = { design: link.design, extras: link.extras, fromLink: true, editedAt: now };
      // A part of the link that was not applied (a malformed compare key) is said; the design opens all the same.
      const unapplied = link.warning === undefined ? '' : ` ${link.warning}`;
      // Storage that cannot be read cannot be written either: the link's design opens, and the user is told.
      if (!saved.ok) return { ...opened, notice: { kind: 'warning', text: t('startup.openedLinkStorage', { error: sentence(saved.error), unapplied }) } };
      if (last === null || designsEqual(last.design, link.design)) {
        if (damaged === '' && unapplied === '') return opened;
        return { ...opened, notice: { kind: 'warning', text: damaged === '' ? unapplied.trim() : t('startup.openedLinkDamaged', { damaged: saved.ok ? saved.warning ?? '' : '', unapplied }) } };
      }
      const kept = keepCopy(storage, t('change.autosaveName'), last.design);
      const text = kept.ok
        ? t('startup.autosaveKept', { name: kept.name })
        : t('startup.autosaveNotKept', { error: clause(kept.error) });
      // The copy's read of the saved list may have set a damaged entry aside: said here, or never.
      const setAside = kept.ok ? kept.setAside.map((note) => ` ${sentence(note)}`).join('') : '';
      return { ...opened, notice: { kind: kept.ok && unapplied === '' && setAside === '' ? 'info' : 'warning', text: `${text}${unapplied}${setAside}` } };
    }
    const instead = t(last === null ? 'startup.defaultDesign' : 'startup.autosavedDesign');
    return {
      design: last?.design ?? defaultDesign,
      fromLink: false,
      editedAt: last?.at ?? now,
      notice: { kind: 'error', text: `${t('startup.linkNotOpened', { error: clause(link.error), instead, damaged })}${saved.ok ? '' : ` ${sentence(saved.error)}`}` },
    };
  }
  const fallback = { design: last?.design ?? defaultDesign, fromLink: false, editedAt: last?.at ?? now };
  if (!saved.ok) return { ...fallback, notice: { kind: 'warning', text: saved.error } };
  if (saved.warning !== undefined) return { ...fallback, notice: { kind: 'warning', text: sentence(saved.warning) } };
  return fallback;
}
