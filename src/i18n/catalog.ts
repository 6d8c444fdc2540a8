import type { MessageKey } from './en';
import { englishList, englishNumber } from './englishIntl';

export type { MessageKey };

/** A message: plain text, or plural forms chosen by Intl.PluralRules on the `count` variable. */
export type Message = string | (Readonly<Partial<Record<Intl.LDMLPluralRule, string>>> & { readonly other: string });
export type Catalog = Readonly<Record<MessageKey, Message>>;
export type Messages = Readonly<Partial<Record<MessageKey, Message>>>;
export type Vars = Readonly<Record<string, string | number>>;

let tag = 'en';
let active: Messages = {};
let intlTag = 'en';
let plurals = new Intl.PluralRules(tag);
// Made at their first use, for other locales: English needs no Intl formatter at all (englishIntl.ts).
let lists: Intl.ListFormat | null = null;
// A formatter takes tens of microseconds to make, and a slider step formats dozens of numbers.
let byDigits = new Map<number, Intl.NumberFormat>();
let mark: string | null = null;
let decorate: ((text: string) => string) | null = null;
// English arrives as a chunk of its own, as every locale does (locales.ts: activateLocale, awaited before the page is
// built), and the lazy chunks add theirs (addEnglish): the first download carries code, not words.
const english: Partial<Record<MessageKey, Message>> = {};

/** Makes `messages` the catalog that t() reads; a key it lacks falls back to English (through `transform`, if given). */
export function useCatalog(locale: string, messages: Messages, transform: ((text: string) => string) | null = null): void {
  tag = locale;
  active = messages;
  decorate = transform;
  intlTag = intlLocale(locale);
  plurals = new Intl.PluralRules(intlTag);
  byDigits = new Map();
  mark = null;
  lists = null;
}

/** The tag Intl formats for: the locale if Intl knows it, else English (a private-use tag such as x-pseudo is refused). */
function intlLocale(locale: string): string {
  try {
    return Intl.PluralRules.supportedLocalesOf(locale).length > 0 ? locale : 'en';
  } catch {
    return 'en';
  }
}

/** Adds English messages that arrived in a lazy chunk. */
export function addEnglish(messages: Messages): void {
  Object.assign(english, messages);
}

/** Every English message known so far (the first download's and the lazy chunks' that have arrived). */
export function englishMessages(): Messages {
  return english;
}

export function locale(): string {
  return tag;
}

/** The text of `key` in the active locale, with each {name} replaced by vars.name (numbers formatted there). */
export function t(key: MessageKey, vars: Vars = {}): string {
  const own = active[key];
  const message = own ?? english[key] ?? key;
  const chosen = typeof message === 'string' ? message : pluralForm(message, vars.count);
  const text = own === undefined && decorate !== null ? decorate(chosen) : chosen;
  return text.replace(/\{(\w+)\}/g, (whole, name: string) => {
    const value = vars[name];
    if (value === undefined) return whole;
    return typeof value === 'number' ? num(value) : value;
  });
}

/**
 * The active locale's text for a key outside the English catalog (a paper's figure caption, whose English is the
 * figure's own), else that English.
 */
export function localText(key: string, english: string): string {
  const own = (active as Readonly<Record<string, Message | undefined>>)[key];
  if (typeof own === 'string') return own;
  return decorate === null ? english : decorate(english);
}

/** A number as the active locale writes it, with the true minus sign (−) of the rest of the page. */
export function num(value: number, digits = 4): string {
  const text = intlTag === 'en' ? englishNumber(value, digits) : numberFormat(digits).format(value);
  return text.replace(/-/g, '−');
}

function numberFormat(digits: number): Intl.NumberFormat {
  let format = byDigits.get(digits);
  if (format === undefined) {
    format = new Intl.NumberFormat(intlTag, { maximumFractionDigits: digits });
    byDigits.set(digits, format);
  }
  return format;
}

/** The active locale's decimal mark ('.' in English, ',' in Italian, Spanish and French). */
export function decimalMark(): string {
  if (intlTag === 'en') return '.';
  mark ??= numberFormat(4).formatToParts(1.5).find((part) => part.type === 'decimal')?.value ?? '.';
  return mark;
}

/** "a, b and c" in the active locale. */
export function list(items: readonly string[]): string {
  if (intlTag === 'en') return englishList(items);
  lists ??= new Intl.ListFormat(intlTag, { type: 'conjunction' });
  return lists.format(items);
}

function pluralForm(message: Exclude<Message, string>, count: string | number | undefined): string {
  if (typeof count !== 'number') return message.other;
  return message[plurals.select(count)] ?? message.other;
}

/** A message named by its key and values, as src/core gives its reasons (core/message.ts: MessageRef has this shape). */
export interface NamedMessage {
  readonly key: string;
  readonly params?: Readonly<Record<string, NamedParam>>;
}
type NamedParam = string | number | NamedMessage | readonly NamedMessage[];

/** A named message in the active locale: numbers with every exact digit (to 12), clauses joined by semicolons. */
export function say(message: NamedMessage): string {
  const vars: Record<string, string | number> = {};
  for (const [name, value] of Object.entries(message.params ?? {})) {
    // count chooses the plural form: a number, as t() reads it.
    vars[name] = typeof value === 'number' ? (name === 'count' ? value : num(value, 12)) : paramText(value);
  }
  return t(message.key as MessageKey, vars);
}

function paramText(value: string | NamedMessage | readonly NamedMessage[]): string {
  if (typeof value === 'string') return value;
  return isClauses(value) ? sayClauses(value) : say(value);
}

const isClauses = (value: NamedMessage | readonly NamedMessage[]): value is readonly NamedMessage[] => Array.isArray(value);

/** Clauses as one sentence: "a; b." */
export function sayClauses(clauses: readonly NamedMessage[]): string {
  return `${clauses.map(say).join('; ')}.`;
}
