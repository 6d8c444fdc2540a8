import { decimalMark } from '../../i18n/catalog';
import { formatNumber } from '../../text/number';

/**
 * A number for running text: formatNumber's digits with the locale's decimal mark (0,5 in Italian). SVG, CSV, link
 * and code keep formatNumber's '.'.
 */
export function localNumber(value: number, digits?: number): string {
  return localDigits(formatNumber(value, digits));
}

/** Digits already written with '.' (String(x), toPrecision) given the locale's decimal mark. */
export function localDigits(text: string): string {
  const mark = decimalMark();
  return mark === '.' ? text : text.replace(/(\d)\.(?=\d)/g, `$1${mark}`);
}

// Where the decimal mark is a comma, numbers side by side are parted by a semicolon: [0,5; 1,5], not [0,5, 1,5].
const separator = (): string => (decimalMark() === ',' ? '; ' : ', ');

/** Items with numbers in a row: "h = 0.5, N = 3", or "h = 0,5; N = 3". */
export const numberList = (items: readonly string[]): string => items.join(separator());

/** "[a, b]", or "[a; b]". */
export const intervalText = (first: string, last: string): string => `[${first}${separator()}${last}]`;

/** "(x, y)", or "(x; y)". */
export const pairText = (x: string, y: string): string => `(${x}${separator()}${y})`;
