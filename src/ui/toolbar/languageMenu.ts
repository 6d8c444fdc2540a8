import { locale, t } from '../../i18n/catalog';
import { LOCALES, resolveLocale } from '../../i18n/locales';
import { uniqueId } from '../dom';
import type { AppState } from '../../state/types';
import type { Dispatch } from '../view';

export interface LanguageMenu {
  /** Follows the state's lang: a language other than the page's is shown after `onSwitch` (a reload, state kept). */
  render(state: AppState): void;
}

/**
 * The toolbar's Language group: a <select> of the shipped locales, each named in its own language. Choosing one
 * writes lang= into the view (so into the link); the page then shows itself in it.
 */
export function createLanguageMenu(group: HTMLElement, dispatch: Dispatch, onSwitch: () => void): LanguageMenu {
  const doc = group.ownerDocument;
  const select = doc.createElement('select');
  select.id = uniqueId('language');
  select.className = 'toolbar-language';
  const label = doc.createElement('label');
  label.htmlFor = select.id;
  label.textContent = t('toolbar.language');
  for (const entry of LOCALES) {
    const option = doc.createElement('option');
    option.value = entry.tag;
    option.lang = entry.tag;
    option.textContent = entry.name;
    select.append(option);
  }
  select.value = locale();
  select.addEventListener('change', (event) => dispatch({ type: 'view/set', view: { lang: select.value } }, event));
  group.append(label, select);

  let seen: string | null | undefined;
  return {
    render(state) {
      const lang = state.view.lang;
      if (seen !== undefined && lang !== seen && resolveLocale(lang, doc.defaultView?.navigator.languages ?? []) !== locale()) onSwitch();
      seen = lang;
    },
  };
}
