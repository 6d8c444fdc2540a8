import { quoted } from '../messages';
import { normalShow, SHOW_VIEWS, type ShowView } from '../view/show';
import type { ExtraKey } from './extraKey';
import { readError, readOk } from './read';
import { t } from '../../i18n/catalog';

/** show=curve,phi: what presentation mode projects, when the lecturer chose it (else the figure's subject). */
export const showKey: ExtraKey<readonly ShowView[]> = {
  read(text) {
    const parts = text.split(',').map((part) => part.trim());
    const unknown = parts.find((part) => !(SHOW_VIEWS as readonly string[]).includes(part));
    if (unknown !== undefined) return readError(t('refuse.link.showUnknown', { view: quoted(unknown), views: SHOW_VIEWS.join(', ') }));
    const views = normalShow(parts);
    return views === null ? readError(t('refuse.link.showNone', { views: SHOW_VIEWS.join(', ') })) : readOk(views);
  },
  write: (views) => views.join(','),
  current: (state) => state.view.show ?? undefined,
  open: (value) => ({ actions: [{ type: 'view/set', view: { show: value ?? null } }] }),
};
