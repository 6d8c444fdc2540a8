import { quoted } from '../messages';
import type { Result } from '../result';
import { parseNumberText } from '../numberText';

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
    if (eq < 0) return readError(`${quoted(part)} is not key=value (truncated link?)`);
    const key = decode(part.slice(0, eq));
    const value = decode(part.slice(eq + 1));
    if (key === null || value === null) return readError(`malformed percent-encoding in ${quoted(part)}`);
    const name = key.trim();
    if (pairs.has(name)) return readError(`duplicate key '${name}'`);
    pairs.set(name, value.trim());
  }
  return readOk(pairs);
}

/** A finite number; `name` is what the message calls it ("h", "pts: point 3: x"). */
export function readNumber(name: string, text: string | undefined): Read<number> {
  if (text === undefined) return readError(`${name} is missing`);
  if (text === '') return readError(`${name} is empty (truncated link?)`);
  const value = parseNumberText(text);
  if (value === undefined || !Number.isFinite(value)) return readError(`${name} must be a finite number, got ${quoted(text)}`);
  return readOk(value);
}

/** One of a few spelled-out values, or the fallback when the key is absent. */
export function readChoice<T>(name: string, text: string | undefined, options: Record<string, T>, fallback: T): Read<T> {
  if (text === undefined) return readOk(fallback);
  const value = Object.hasOwn(options, text) ? options[text] : undefined;
  if (value === undefined) return readError(`${name} must be ${Object.keys(options).join(' or ')}, got ${quoted(text)}`);
  return readOk(value);
}
