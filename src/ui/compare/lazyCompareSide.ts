import type { Layout } from '../layout';
import { compareChunk } from '../lazy/chunks';
import { lazyView } from '../lazy/lazyView';
import type { CompareSideOptions, CompareSideView } from './compareSide';
import { t } from '../../i18n/catalog';

/**
 * Side by side with its code loaded on first use (compareChunk): built as soon as the chunk is there, asked for
 * at once by a state that shows two editors. A link that opens side by side has it loaded before the first frame.
 */
export function createLazyCompareSide(layout: Layout, options: CompareSideOptions & { readonly notify: (text: string) => void }): CompareSideView {
  let side: CompareSideView | null = null;
  const view = lazyView({
    chunk: compareChunk,
    what: t('modes.sideBySide'),
    needed: (state) => state.design.compare !== undefined,
    // The second editor is built as soon as it can be: it was asked for, by a click or a link.
    atOnce: true,
    notify: options.notify,
    build: (module) => (side = module.createCompareSideView(layout, options)),
  });
  return {
    render: (state, frame) => view.render(state, frame),
    fit: () => side?.fit(),
    crash: () => side?.crash(),
  };
}
