import type { EditorView } from '../editor/editor';
import { nonvisualChunk } from '../lazy/chunks';
import { lazyView } from '../lazy/lazyView';
import type { View } from '../view';
import type { NonVisualRegions } from './nonvisual';

/** The non-visual views, built when their chunk arrives (after the first frame); a failed load is told in a notice. */
export function createLazyNonVisual(regions: NonVisualRegions, editor: EditorView, notify: (text: string) => void): View {
  const win = regions.editor.ownerDocument.defaultView ?? window;
  return lazyView({
    chunk: nonvisualChunk,
    what: 'Listen, Describe and Data table',
    notify,
    build: (m) => m.createNonVisual(regions, editor, m.createListener(regions.editor.ownerDocument, m.browserAudio(win))),
  });
}
