const DECIMAL = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/;
const SPECIAL = /^[+-]?(?:Infinity|NaN)$/;

/**
 * The number a hand-typed decimal stands for (a leading '−' is read as '-'), NaN and ±Infinity included
 * so that callers can say "must be finite"; undefined for anything that is not a plain number.
 */
export function parseNumberText(text: string): number | undefined {
  const t = text.trim().replace(/^\u2212/, '-');
  if (DECIMAL.test(t) || SPECIAL.test(t)) return Number(t);
  return undefined;
}

/**
 * The shortest text that reads back as exactly x, with −0 written as 0 and no '+' in an exponent (1e21, not
 * 1e+21), so that the text survives a link, where some readers take '+' for a space.
 */
export function formatNumber(x: number): string {
  return String(x === 0 ? 0 : x).replace('e+', 'e');
}
