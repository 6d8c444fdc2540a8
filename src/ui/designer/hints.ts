import type { HintId } from '../../state/designer/index';
import type { AppState } from '../../state/types';
import type { Dispatch, View } from '../view';
import { t } from '../../i18n/catalog';

/**
 * The first-visit hints, as a row in the page's flow (under the toolbar), so that they never cover a control.
 * Each has its own dismiss button; the state says which are left, and the app remembers the rest.
 */
export function createHints(parent: HTMLElement, dispatch: Dispatch): View {
  const doc = parent.ownerDocument;
  const list = doc.createElement('ul');
  list.className = 'hints';
  list.setAttribute('aria-label', t('designer.hints'));
  list.hidden = true;
  parent.append(list);
  let shown: readonly HintId[] | null = null;

  return {
    render(state: AppState) {
      const { hints } = state.designer;
      if (hints === shown) return;
      shown = hints;
      list.hidden = hints.length === 0;
      // The row goes with its last hint, gap and all.
      parent.hidden = hints.length === 0;
      const focusedHint = list.contains(doc.activeElement) ? (doc.activeElement as HTMLElement).dataset.hint : undefined;
      list.replaceChildren(
        ...hints.map((hint) => {
          const item = doc.createElement('li');
          item.className = 'hint';
          const text = doc.createElement('span');
          text.textContent = t(`designer.hint.${hint}`);
          const dismiss = doc.createElement('button');
          dismiss.type = 'button';
          dismiss.className = 'hint-dismiss';
          dismiss.dataset.hint = hint;
          dismiss.textContent = '×';
          dismiss.setAttribute('aria-label', t('designer.dismissHint', { name: t(`designer.hint.${hint}.name`) }));
          dismiss.title = t('designer.dismissThis');
          dismiss.addEventListener('click', (event) => dispatch({ type: 'designer/dismissHint', hint }, event));
          item.append(text, dismiss);
          return item;
        }),
      );
      // Dismissing with the keyboard moves focus on to the next hint's button rather than dropping it on the page.
      if (focusedHint !== undefined) list.querySelector<HTMLButtonElement>('button')?.focus();
    },
  };
}
