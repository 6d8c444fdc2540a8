import { t } from '../../i18n/catalog';
import type { EditorView } from '../editor/editor';
import { nonvisualChunk } from '../lazy/chunks';
import { lazyView } from '../lazy/lazyView';
import type { View } from '../view';
import type { Listener } from './listen';
import type { NonVisualRegions } from './nonvisual';

/** The page's one player, shared by both editors side by side: one trace at a time, one speed and volume. */
let shared: Listener | null = null;

/** The non-visual views, built when their chunk arrives (after the first frame); a failed load is told in a notice. */
export function createLazyNonVisual(regions: NonVisualRegions, editor: EditorView, notify: (text: string) => void): View {
  const doc = regions.editor.ownerDocument;
  const win = doc.defaultView ?? window;
  return lazyView({
    chunk: nonvisualChunk,
    what: t('nonvisual.chunk'),
    notify,
    build: (m) => m.createNonVisual(regions, editor, (shared ??= m.createListener(doc, m.browserAudio(win)))),
  });
}
