import { quoted } from '../messages';
import { normalShow, SHOW_VIEWS, type ShowView } from '../view/show';
import type { ExtraKey } from './extraKey';
import { readError, readOk } from './read';

/** show=curve,phi: what presentation mode projects, when the lecturer chose it (else the figure's subject). */
export const showKey: ExtraKey<readonly ShowView[]> = {
  read(text) {
    const parts = text.split(',').map((part) => part.trim());
    const unknown = parts.find((part) => !(SHOW_VIEWS as readonly string[]).includes(part));
    if (unknown !== undefined) return readError(`show lists ${quoted(unknown)}; it takes ${SHOW_VIEWS.join(', ')}`);
    const views = normalShow(parts);
    return views === null ? readError(`show must name at least one of ${SHOW_VIEWS.join(', ')}`) : readOk(views);
  },
  write: (views) => views.join(','),
  current: (state) => state.view.show ?? undefined,
  open: (value) => ({ actions: [{ type: 'view/set', view: { show: value ?? null } }] }),
};
