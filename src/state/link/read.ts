import { quoted } from '../messages';
import type { Result } from '../result';
import { parseNumberText } from '../numberText';
import { t } from '../../i18n/catalog';

/** A value read from link text, or a message naming the key and what it allows. */
export type Read<T> = Result<{ readonly value: T }>;

export const readOk = <T>(value: T): Read<T> => ({ ok: true, value });
export const readError = <T = never>(error: string): Read<T> => ({ ok: false, error });

/**
 * decodeURIComponent that keeps '+' as '+': a fragment is not a form, and a number such as 1e+21 typed by
 * hand must not turn into '1e 21'.
 */
function decode(text: string): string | null {
  try {
    return decodeURIComponent(text);
  } catch {
    return null;
  }
}

/** Splits "a=1&b=2" into a Map, refusing malformed escapes and duplicate keys. */
export function splitPairs(text: string): Read<Map<string, string>> {
  const pairs = new Map<string, string>();
  for (const part of text.split('&')) {
    if (part.trim() === '') continue;
    const eq = part.indexOf('=');
    if (eq < 0) return readError(t('link.notKeyValue', { part: quoted(part) }));
    const key = decode(part.slice(0, eq));
    const value = decode(part.slice(eq + 1));
    if (key === null || value === null) return readError(t('link.percent', { part: quoted(part) }));
    const name = key.trim();
    if (pairs.has(name)) return readError(t('link.duplicate', { name }));
    pairs.set(name, value.trim());
  }
  return readOk(pairs);
}

/** A finite number; `name` is what the message calls it ("h", "pts: point 3: x"). */
export function readNumber(name: string, text: string | undefined): Read<number> {
  if (text === undefined) return readError(t('link.missing', { name }));
  if (text === '') return readError(t('link.empty', { name }));
  const value = parseNumberText(text);
  if (value === undefined || !Number.isFinite(value)) return readError(t('link.notFinite', { name, text: quoted(text) }));
  return readOk(value);
}

/** One of a few spelled-out values, or the fallback when the key is absent. */
export function readChoice<T>(name: string, text: string | undefined, options: Record<string, T>, fallback: T): Read<T> {
  if (text === undefined) return readOk(fallback);
  const value = Object.hasOwn(options, text) ? options[text] : undefined;
  if (value === undefined) return readError(t('link.choice', { name, options: Object.keys(options).join(` ${t('link.or')} `), text: quoted(text) }));
  return readOk(value);
}
