import { checkExpression, customMask, type Result } from '../../core/index';
import { formatNumber, parseNumberText } from '../numberText';
import { MAX_COEFFICIENTS_TEXT, MAX_CUSTOM_LENGTH } from '../../core/budgets';
import { maskRefusalText } from './maskRefusal';
import { t } from '../../i18n/catalog';
import { coreErrorText } from '../../i18n/coreErrors';

/** The coefficients read from text, or why they cannot be. */
export type CoefficientsRead = Result<{ readonly value: number[] }>;

const FRACTION = /^([+-]?\d+)\s*\/\s*(\d+)$/;

/**
 * The numbers of a custom mask from text such as "-1/16, 0, 9/16, 1, 9/16, 0, -1/16": entries separated by
 * commas (or spaces, semicolons), each a decimal, a fraction p/q or a constant expression like (1+sqrt(3))/4.
 * A '−' is read as '-'. The message of a bad entry names it (a_3) and says what is wrong.
 */
export function parseCoefficients(text: string): CoefficientsRead {
  if (text.length > MAX_COEFFICIENTS_TEXT) return { ok: false, error: t('refuse.mask.textLong', { max: String(MAX_COEFFICIENTS_TEXT) }) };
  const entries = splitEntries(text.replace(/\u2212/g, '-'));
  if (entries.length === 0) return { ok: false, error: t('refuse.mask.enter') };
  if (entries.length > MAX_CUSTOM_LENGTH) return { ok: false, error: t('refuse.mask.tooMany', { max: String(MAX_CUSTOM_LENGTH), count: String(entries.length) }) };
  const value: number[] = [];
  for (const [k, entry] of entries.entries()) {
    const read = readEntry(entry);
    if (typeof read === 'string') return { ok: false, error: `a_${k} = '${clip(entry)}': ${read}` };
    value.push(read);
  }
  return { ok: true, value };
}

/** The coefficients as text: each as its exact fraction when it is one with a denominator up to 2^20, else its shortest decimal. */
export function formatCoefficients(a: readonly number[]): string {
  return a.map(coefficientText).join(', ');
}

/** One coefficient in a link: "9/16", "0", "0.6830127018922193" (no spaces). */
export function coefficientText(x: number): string {
  const fraction = exactFraction(x);
  if (fraction === null || fraction[1] === 1) return formatNumber(x);
  return `${fraction[0]}/${fraction[1]}`;
}

/** Why the coefficients and M do not make a mask (customMask's message, phase sums included), or null. */
export function customMaskError(a: readonly number[], M: number): string | null {
  try {
    customMask(a, M);
    return null;
  } catch (error) {
    if (error instanceof RangeError) return maskRefusalText(error.message);
    throw error;
  }
}

/** Top-level entries: separated by commas, semicolons or blanks outside parentheses. */
function splitEntries(text: string): string[] {
  const entries: string[] = [];
  let depth = 0;
  let current = '';
  const flush = () => {
    if (current.trim() !== '') entries.push(current.trim());
    current = '';
  };
  for (const c of text) {
    if (c === '(') depth++;
    if (c === ')') depth = Math.max(0, depth - 1);
    if (depth === 0 && (c === ',' || c === ';' || c === '\n')) flush();
    else current += c;
  }
  flush();
  // Blanks separate entries too, where no operator joins the pieces ("1 2 1" is three numbers, "1 / 2" one).
  return entries.flatMap((entry) => (/^[\d.eE+-]+(\s+[\d.eE+-]+)+$/.test(entry) && !/\s[+-]\s/.test(entry) ? entry.split(/\s+/) : [entry]));
}

function readEntry(entry: string): number | string {
  const plain = parseNumberText(entry);
  if (plain !== undefined) return Number.isFinite(plain) ? plain : t('refuse.mask.notFinite');
  const fraction = FRACTION.exec(entry);
  if (fraction) {
    const [p, q] = [Number(fraction[1]), Number(fraction[2])];
    if (q === 0) return t('refuse.mask.divides');
    return Number.isFinite(p / q) ? p / q : t('refuse.mask.notFinite');
  }
  const check = checkExpression(entry);
  if (!check.ok) return coreErrorText(check.error);
  const value = check.f(0);
  if (check.f(1) !== value && !(Number.isNaN(value) && Number.isNaN(check.f(1)))) return t('refuse.mask.constant');
  return Number.isFinite(value) ? value : t('refuse.mask.notFinite');
}

/** [p, q] with p/q === x exactly as doubles and 1 ≤ q ≤ 2^20, the smallest such q (continued fractions), or null. */
export function exactFraction(x: number): [number, number] | null {
  if (!Number.isFinite(x)) return null;
  if (Number.isInteger(x)) return [x, 1];
  let [h0, h1, k0, k1] = [0, 1, 1, 0];
  let r = Math.abs(x);
  for (let i = 0; i < 40; i++) {
    const a = Math.floor(r);
    [h0, h1] = [h1, a * h1 + h0];
    [k0, k1] = [k1, a * k1 + k0];
    if (k1 > 2 ** 20) return null;
    const p = Math.sign(x) * h1;
    if (p / k1 === x) return [p, k1];
    const frac = r - a;
    if (frac === 0) return null;
    r = 1 / frac;
  }
  return null;
}

const clip = (text: string): string => (text.length > 24 ? `${text.slice(0, 24)}…` : text);
