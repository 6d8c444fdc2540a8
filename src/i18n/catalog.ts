import { en, type MessageKey } from './en';

export type { MessageKey };

/** A message: plain text, or plural forms chosen by Intl.PluralRules on the `count` variable. */
export type Message = string | (Readonly<Partial<Record<Intl.LDMLPluralRule, string>>> & { readonly other: string });
export type Catalog = Readonly<Record<MessageKey, Message>>;
export type Vars = Readonly<Record<string, string | number>>;

let tag = 'en';
let active: Readonly<Partial<Record<MessageKey, Message>>> = en;
let plurals = new Intl.PluralRules(tag);
let numbers = new Intl.NumberFormat(tag);

/** Makes `messages` the catalog that t() reads; a key it lacks falls back to English. */
export function useCatalog(locale: string, messages: Readonly<Partial<Record<MessageKey, Message>>>): void {
  tag = locale;
  active = messages;
  plurals = new Intl.PluralRules(locale);
  numbers = new Intl.NumberFormat(locale);
}

export function locale(): string {
  return tag;
}

/** The text of `key` in the active locale, with each {name} replaced by vars.name (numbers formatted there). */
export function t(key: MessageKey, vars: Vars = {}): string {
  const message = active[key] ?? en[key];
  const text = typeof message === 'string' ? message : pluralForm(message, vars.count);
  return text.replace(/\{(\w+)\}/g, (whole, name: string) => {
    const value = vars[name];
    if (value === undefined) return whole;
    return typeof value === 'number' ? numbers.format(value) : value;
  });
}

function pluralForm(message: Exclude<Message, string>, count: string | number | undefined): string {
  if (typeof count !== 'number') return message.other;
  return message[plurals.select(count)] ?? message.other;
}
