import { defaultCompareScheme } from '../../state/compare/side';
import type { AppState } from '../../state/types';
import { textButton } from '../dom';
import { setAttr } from '../draw/domWrites';
import type { Dispatch, View } from '../view';
import { t } from '../../i18n/catalog';

/**
 * The Compare button: side by side on (the second editor opens with the current scheme's B-spline, or a ripplet
 * beside a B-spline) and off again; each is one undo step. One in each parent (the toolbar's View group and the
 * presentation bar), of which only one is ever shown.
 */
export function createCompareToggle(
  parents: readonly HTMLElement[],
  options: { readonly dispatch: Dispatch; readonly getState: () => AppState },
): View {
  const toggle = (event: Event): void => {
    const { design } = options.getState();
    options.dispatch({ type: 'design/setCompare', scheme: design.compare === undefined ? defaultCompareScheme(design.scheme) : null }, event);
  };
  const buttons = parents.map((parent) => {
    const button = textButton(parent, t('modes.compare'), 'side-by-side-toggle', toggle);
    button.title = t('modes.compare.title');
    return button;
  });
  return {
    render(state) {
      for (const button of buttons) setAttr(button, 'aria-pressed', String(state.design.compare !== undefined));
    },
  };
}
