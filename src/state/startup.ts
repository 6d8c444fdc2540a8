import { readStoredDesign, AUTOSAVE_KEY } from './autosave';
import { defaultDesign } from './defaults';
import { designsEqual } from './design';
import { parseHash } from './hash';
import { keepCopy } from './savedDesigns';
import type { KeyValueStorage } from './storage';
import type { Design, Notice } from './types';

/** The design the app opens with, and what to tell the user about how it was chosen. */
export interface Startup {
  readonly design: Design;
  readonly notice?: { readonly kind: Notice['kind']; readonly text: string };
}

/**
 * A valid share link wins over the autosave; the autosave, if different, is first kept as a saved design so that
 * editing the link's design cannot overwrite it. An invalid link says why and falls back to the autosave or the default.
 */
export function startupDesign(hash: string, storage: KeyValueStorage | null): Startup {
  const saved = readStoredDesign(storage, AUTOSAVE_KEY, 'the autosave');
  const autosaved = saved.ok ? saved.design : null;
  if (hash.trim().replace(/^#/, '').trim() !== '') {
    const link = parseHash(hash);
    if (link.ok) {
      // A part of the link that was not applied (a malformed compare key) is said; the design opens all the same.
      const unapplied = link.warning === undefined ? undefined : { kind: 'warning' as const, text: link.warning };
      if (autosaved === null || designsEqual(autosaved, link.design)) return unapplied === undefined ? { design: link.design } : { design: link.design, notice: unapplied };
      const kept = keepCopy(storage, 'Autosave', autosaved);
      const text = kept.ok
        ? `Opened the shared link; your autosaved design is still in Saved designs → '${kept.name}'.`
        : `Opened the shared link; your autosaved design could not be kept (${kept.error}) and will be replaced once you edit.`;
      const kind = kept.ok && unapplied === undefined ? 'info' : 'warning';
      return { design: link.design, notice: { kind, text: unapplied === undefined ? text : `${text} ${unapplied.text}` } };
    }
    const instead = autosaved === null ? 'the default design' : 'your autosaved design';
    return { design: autosaved ?? defaultDesign, notice: { kind: 'error', text: `The shared link was not opened: ${link.error}. Showing ${instead} instead.` } };
  }
  if (!saved.ok) return { design: defaultDesign, notice: { kind: 'warning', text: saved.error } };
  return { design: autosaved ?? defaultDesign };
}
