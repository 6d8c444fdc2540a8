import { describe, expect, it } from 'vitest';
import { en } from '../../../src/i18n/en';
import late from '../../../src/i18n/late';
import { LOCALES, matchLocale, resolveLocale } from '../../../src/i18n/locales';
import type { Message, Messages } from '../../../src/i18n/catalog';
import { FIGURES } from '../../../src/state/figures';
import { figureSides } from '../../../src/state/compare/figures';
import { builtinLessonTexts } from '../../../src/state/course/builtin/local';
import { BUILTIN_LESSON_IDS } from '../../../src/state/course/builtinIds';
import it_ from '../../../src/i18n/it/index';
import es from '../../../src/i18n/es/index';
import fr from '../../../src/i18n/fr/index';

const SHIPPED: Readonly<Record<string, Messages>> = { it: it_, es, fr };
const english: Readonly<Record<string, Message>> = { ...en, ...late };

/** The {names} a message fills in, over all its plural forms. */
function placeholders(message: Message): string[] {
  const texts = typeof message === 'string' ? [message] : Object.values(message);
  return [...new Set(texts.flatMap((text) => [...(text ?? '').matchAll(/\{(\w+)\}/g)].map((m) => m[1]!)))].sort();
}

/** The figure keys a locale translates: each figure's title and caption, and the side captions of left/right ones. */
const FIGURE_KEYS = FIGURES.flatMap((figure) => [
  `figure.${figure.id}.title`,
  `figure.${figure.id}.caption`,
  ...(figureSides(figure) === null ? [] : [`figure.${figure.id}.left`, `figure.${figure.id}.right`]),
]);

/** The built-in lessons' texts a locale translates, with their English (state/course/builtin/local.ts). */
const LESSON_TEXTS: Readonly<Record<string, string>> = Object.assign({}, ...BUILTIN_LESSON_IDS.map(builtinLessonTexts));
const LESSON_KEYS = Object.keys(LESSON_TEXTS);

/** The inline maths of a lesson's text, in order. */
const maths = (text: string): string[] => text.match(/\$[^$\n]+\$/g) ?? [];

describe('every shipped locale', () => {
  it('is in the menu and has a catalog', () => {
    expect(LOCALES.map((l) => l.tag).sort()).toEqual(['en', ...Object.keys(SHIPPED)].sort());
  });

  for (const [tag, messages] of Object.entries(SHIPPED)) {
    const own = messages as Readonly<Record<string, Message>>;
    it(`${tag} has every English key, with the same {placeholders}`, () => {
      const missing = Object.keys(english).filter((key) => own[key] === undefined);
      expect(missing, `${tag} misses these keys`).toEqual([]);
      const different = Object.keys(english).filter((key) => own[key] !== undefined && placeholders(own[key]).join() !== placeholders(english[key]!).join());
      expect(different, `${tag} fills in other {names} in`).toEqual([]);
    });

    it(`${tag} has no key English lacks, and a plural message has its 'other' form`, () => {
      const extra = Object.keys(own).filter((key) => english[key] === undefined && !FIGURE_KEYS.includes(key) && !LESSON_KEYS.includes(key));
      expect(extra).toEqual([]);
      const noOther = Object.entries(own).filter(([, message]) => typeof message !== 'string' && typeof message.other !== 'string');
      expect(noOther.map(([key]) => key)).toEqual([]);
    });

    it(`${tag} translates every figure's title and caption`, () => {
      expect(FIGURE_KEYS.filter((key) => typeof own[key] !== 'string' || own[key] === '')).toEqual([]);
    });

    it(`${tag} translates every built-in lesson, keeping the maths of each text as it is`, () => {
      expect(LESSON_KEYS.length).toBeGreaterThan(50);
      // A text without words ("k = 4: Φ_{5,6,2}") may stay as it is.
      expect(LESSON_KEYS.filter((key) => typeof own[key] !== 'string' || own[key] === '' || (own[key] === LESSON_TEXTS[key] && /\p{L}{3}/u.test(LESSON_TEXTS[key]!)))).toEqual([]);
      expect(LESSON_KEYS.filter((key) => maths(own[key] as string).join('|') !== maths(LESSON_TEXTS[key]!).join('|'))).toEqual([]);
    });

    it(`${tag} translates: most of its messages differ from the English`, () => {
      const same = Object.keys(english).filter((key) => own[key] === english[key]);
      // Names and symbols stay as they are (Ripplet, φ, S f, 'z = {z}…'); a copied file of English does not pass.
      expect(same.length / Object.keys(english).length).toBeLessThan(0.1);
    });
  }
});

describe('choosing the locale', () => {
  it('takes lang= first, then the browser languages in order, then English', () => {
    expect(resolveLocale('it', ['fr-FR', 'es'])).toBe('it');
    expect(resolveLocale(null, ['de-DE', 'fr-CA', 'es'])).toBe('fr');
    expect(resolveLocale('zz', ['es-MX'])).toBe('es');
    expect(resolveLocale(null, ['de', 'ja'])).toBe('en');
    expect(matchLocale('IT_ch')).toBe('it');
  });
});
