import { addEnglish, useCatalog, type Messages } from './catalog';
import { pseudo } from './pseudo';

/** The shipped locales, each named in its own language (the language menu lists them so, in every locale). */
export const LOCALES = [
  { tag: 'en', name: 'English' },
  { tag: 'it', name: 'Italiano' },
  { tag: 'es', name: 'Español' },
  { tag: 'fr', name: 'Français' },
] as const;

/** Not shipped in the menu: English made longer and accented, for the layout's overflow tests (lang=x-pseudo). */
export const PSEUDO = 'x-pseudo';

export type LocaleTag = (typeof LOCALES)[number]['tag'] | typeof PSEUDO;

// One chunk per locale, loaded only when it is asked for: the first download holds English alone.
const LOADERS: Record<Exclude<LocaleTag, 'en' | typeof PSEUDO>, () => Promise<{ readonly default: Messages }>> = {
  it: () => import('./it/index'),
  es: () => import('./es/index'),
  fr: () => import('./fr/index'),
};

/** The shipped locale a language tag asks for ('it-CH' → 'it'), or null. */
export function matchLocale(asked: string): LocaleTag | null {
  const lower = asked.trim().toLowerCase();
  if (lower === PSEUDO) return PSEUDO;
  const base = lower.split(/[-_]/)[0] ?? '';
  return LOCALES.find((entry) => entry.tag === base)?.tag ?? null;
}

/** The link's lang= first, then the browser's languages in order, then English. */
export function resolveLocale(linkLang: string | null, browser: readonly string[]): LocaleTag {
  for (const asked of [linkLang, ...browser]) {
    if (asked === null) continue;
    const match = matchLocale(asked);
    if (match !== null) return match;
  }
  return 'en';
}

let english: Promise<void> | null = null;

/** English, the fallback of every locale and the source of the pseudo-locale: loaded once, beside the chosen locale. */
function loadEnglish(): Promise<void> {
  english ??= import('./en/index').then(({ en }) => addEnglish(en));
  return english;
}

/** Loads and activates a locale, with the English that every locale falls back to. */
export async function activateLocale(tag: LocaleTag): Promise<void> {
  if (tag === 'en' || tag === PSEUDO) {
    await loadEnglish();
    return tag === 'en' ? useCatalog('en', {}) : useCatalog(PSEUDO, {}, pseudo);
  }
  const [{ default: messages }] = await Promise.all([LOADERS[tag](), loadEnglish()]);
  useCatalog(tag, messages);
}
