import { choiceOf } from '../../state/params';
import type { SchemeChoice } from '../../state/types';
import { schemeChoices } from '../format/scheme';
import type { Dispatch, View } from '../view';
import { labelledSelect, setValue } from '../dom';
import { t } from '../../i18n/catalog';

const isChoice = (value: string): value is SchemeChoice => schemeChoices().some((choice) => choice.value === value);

/** The Scheme selector: B-spline, Pitolli, GPP (m, h), GPP (m, h, l); a change dispatches chooseScheme. */
export function createSchemeSelect(parent: HTMLElement, dispatch: Dispatch, options: { readonly name?: string } = {}): View {
  const select = labelledSelect(parent, t('controls.scheme'), schemeChoices());
  // A second selector on the page keeps the visible word and says which editor it is for.
  if (options.name !== undefined) select.setAttribute('aria-label', options.name);
  select.addEventListener('change', (event) => {
    if (isChoice(select.value)) dispatch({ type: 'design/chooseScheme', choice: select.value }, event);
  });
  return {
    render(state) {
      setValue(select, choiceOf(state.design.scheme));
    },
  };
}
