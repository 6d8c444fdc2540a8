const SUPERSCRIPT: Readonly<Record<string, string>> = {
  '0': '⁰', '1': '¹', '2': '²', '3': '³', '4': '⁴', '5': '⁵', '6': '⁶', '7': '⁷', '8': '⁸', '9': '⁹', '-': '⁻', '+': '',
};

/** An integer as superscript digits, for C², 10⁻⁵ and z². */
export function superscript(n: number): string {
  return Array.from(String(Math.trunc(n)), (ch) => SUPERSCRIPT[ch] ?? ch).join('');
}

const SUBSCRIPT = '₀₁₂₃₄₅₆₇₈₉';

/** A non-negative integer as subscript digits, for a₀ … a_K. */
export function subscript(n: number): string {
  return Array.from(String(Math.max(0, Math.trunc(n))), (digit) => SUBSCRIPT[Number(digit)] ?? digit).join('');
}

/**
 * value to `digits` significant digits for reading, trailing zeros dropped, with a true minus sign;
 * very small or large magnitudes as m × 10ⁿ.
 */
export function formatNumber(value: number, digits = 4): string {
  if (Number.isNaN(value)) return 'NaN';
  if (!Number.isFinite(value)) return value > 0 ? '∞' : '−∞';
  if (value === 0) return '0';
  const sign = value < 0 ? '−' : '';
  const magnitude = Math.abs(value);
  const [mantissa = '', exponent] = magnitude.toExponential(digits - 1).split('e');
  const power = Number(exponent);
  if (power < -4 || power >= 6) return `${sign}${trimZeros(mantissa)} × 10${superscript(power)}`;
  return `${sign}${String(Number(magnitude.toPrecision(digits)))}`;
}

/** A value for an <input type="number">: rounding noise such as 0.30000000000000004 removed, ASCII only. */
export function inputValueText(value: number): string {
  return Number.isFinite(value) ? String(Number(value.toPrecision(12))) : '';
}

/** A duration in milliseconds, as "3.2 ms"; sub-millisecond values keep two significant digits. */
export function formatMs(ms: number): string {
  if (!Number.isFinite(ms) || ms < 0) return '—';
  return `${ms < 1 ? formatNumber(ms, 2) : ms < 100 ? ms.toFixed(1) : ms.toFixed(0)} ms`;
}

function trimZeros(text: string): string {
  return text.includes('.') ? text.replace(/\.?0+$/, '') : text;
}

/** A number as the theorems' reasons write it: in full, with a true minus sign (U+2212), as in the papers. */
export function fullNumber(value: number): string {
  return value < 0 ? `−${String(-value)}` : String(value);
}
