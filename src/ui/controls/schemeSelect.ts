import { choiceOf } from '../../state/params';
import type { SchemeChoice } from '../../state/types';
import { SCHEME_CHOICES } from '../format/scheme';
import type { Dispatch, View } from '../view';
import { labelledSelect, setValue } from '../dom';

const isChoice = (value: string): value is SchemeChoice => SCHEME_CHOICES.some((choice) => choice.value === value);

/** The Scheme selector: B-spline, Pitolli, GPP (m, h), GPP (m, h, l); a change dispatches chooseScheme. */
export function createSchemeSelect(parent: HTMLElement, dispatch: Dispatch): View {
  const select = labelledSelect(parent, 'Scheme', SCHEME_CHOICES);
  select.addEventListener('change', (event) => {
    if (isChoice(select.value)) dispatch({ type: 'chooseScheme', choice: select.value }, event);
  });
  return {
    render(state) {
      setValue(select, choiceOf(state.design.scheme));
    },
  };
}
