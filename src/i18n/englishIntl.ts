// English numbers and lists without Intl: a renderer's first NumberFormat loads ICU's number data, 20–35 ms of CPU
// in one go, and its first ListFormat over 10 ms, the longest pieces of the page's load. Other locales use Intl.

/**
 * A number as Intl.NumberFormat('en', { maximumFractionDigits }) writes it. Intl rounds the shortest decimal that
 * reads back as the double (String's digits), half away from zero.
 */
export function englishNumber(value: number, maxFraction: number): string {
  if (Number.isNaN(value)) return 'NaN';
  const sign = value < 0 || Object.is(value, -0) ? '-' : '';
  if (!Number.isFinite(value)) return `${sign}∞`;
  const [mantissa = '', exponent = '0'] = String(Math.abs(value)).split('e');
  const [whole = '', fraction = ''] = mantissa.split('.');
  let digits = whole + fraction;
  // The decimal point stands after `point` digits (negative or beyond the digits: zeros between).
  let point = whole.length + Number(exponent);
  const keep = point + maxFraction;
  if (keep < digits.length) {
    const up = keep >= 0 && digits.charCodeAt(keep) >= 53; // '5'
    digits = keep > 0 ? digits.slice(0, keep) : '';
    if (keep < 0) point = 0;
    if (up) {
      const longer = incremented(digits);
      if (longer.length > digits.length) point += 1;
      digits = longer;
    }
  }
  if (point > digits.length) digits += '0'.repeat(point - digits.length);
  if (point < 1) {
    digits = '0'.repeat(1 - point) + digits;
    point = 1;
  }
  const integer = digits.slice(0, point).replace(/^0+(?=\d)/, '');
  const decimals = digits.slice(point).replace(/0+$/, '');
  return `${sign}${grouped(integer)}${decimals === '' ? '' : `.${decimals}`}`;
}

/** A string of decimal digits plus one ('' reads as 0). */
function incremented(digits: string): string {
  let i = digits.length - 1;
  while (i >= 0 && digits[i] === '9') i--;
  if (i < 0) return `1${'0'.repeat(digits.length)}`;
  return digits.slice(0, i) + String.fromCharCode(digits.charCodeAt(i) + 1) + '0'.repeat(digits.length - 1 - i);
}

function grouped(integer: string): string {
  if (integer.length <= 3) return integer;
  const head = integer.length % 3;
  const groups = integer.slice(head).match(/\d{3}/g) ?? [];
  return (head > 0 ? [integer.slice(0, head), ...groups] : groups).join(',');
}

/** Items as Intl.ListFormat('en', { type: 'conjunction' }) joins them: "a", "a and b", "a, b, and c". */
export function englishList(items: readonly string[]): string {
  if (items.length <= 2) return items.join(' and ');
  return `${items.slice(0, -1).join(', ')}, and ${items[items.length - 1]!}`;
}
