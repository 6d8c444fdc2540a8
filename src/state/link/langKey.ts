import type { ExtraKey } from './extraKey';
import { readError, readOk } from './read';
import { t } from '../../i18n/catalog';

/** A language tag as BCP 47 writes it (it, pt-BR, x-pseudo), and nothing else. */
const TAG = /^[A-Za-z]{1,8}(-[A-Za-z0-9]{1,8})*$/;

/** lang=it: the page's language, chosen in the language menu or by the link; the design never depends on it. */
export const langKey: ExtraKey<string> = {
  read: (text) => (TAG.test(text.trim()) ? readOk(text.trim()) : readError(t('refuse.link.lang'))),
  write: (tag) => tag,
  current: (state) => state.view.lang ?? undefined,
  // A link without lang= (a lesson step's state, a link pasted from elsewhere) keeps the page's language.
  open: (value) => ({ actions: value === undefined ? [] : [{ type: 'view/set', view: { lang: value } }] }),
};

/** The lang= of a link, read before anything else: the page's words are chosen before it is built. */
export function langOfLink(hash: string): string | null {
  for (const part of hash.replace(/^#/, '').split('&')) {
    const [key, value] = part.split('=');
    if (key?.trim() !== 'lang' || value === undefined) continue;
    const read = langKey.read(decodeURIComponentSafe(value));
    return read.ok ? read.value : null;
  }
  return null;
}

function decodeURIComponentSafe(text: string): string {
  try {
    return decodeURIComponent(text);
  } catch {
    return text;
  }
}
