/** A rational number p/q in lowest terms, q ≥ 1; the sign is carried by the numerator. */
export interface Fraction {
  readonly numerator: number;
  readonly denominator: number;
}

export const MAX_DENOMINATOR = 4096;
export const FRACTION_TOLERANCE = 1e-12;

/**
 * The simple fraction p/q equal to value within `tolerance`, with q ≤ maxDenominator; null when there is none.
 * The continued-fraction convergents of |value| are tried in order, so the smallest such q is found.
 */
export function toFraction(
  value: number,
  maxDenominator = MAX_DENOMINATOR,
  tolerance = FRACTION_TOLERANCE,
): Fraction | null {
  if (!Number.isFinite(value)) return null;
  const sign = value < 0 ? -1 : 1;
  const x = Math.abs(value);
  // Convergents h/k of x = [c0; c1, c2, …]: h_n = c_n h_{n−1} + h_{n−2}, likewise k.
  let [h0, h1] = [0, 1];
  let [k0, k1] = [1, 0];
  let rest = x;
  for (let step = 0; step < 64; step += 1) {
    const c = Math.floor(rest);
    [h0, h1] = [h1, c * h1 + h0];
    [k0, k1] = [k1, c * k1 + k0];
    if (k1 > maxDenominator) return null;
    if (Math.abs(x - h1 / k1) <= tolerance) {
      return { numerator: h1 === 0 ? 0 : sign * h1, denominator: k1 };
    }
    const fractional = rest - c;
    if (fractional === 0) return null;
    rest = 1 / fractional;
  }
  return null;
}

/** The fraction as text, "7/9", "−1/16" or "3" (with a true minus sign). */
export function fractionText(fraction: Fraction): string {
  const sign = fraction.numerator < 0 ? '−' : '';
  const p = Math.abs(fraction.numerator);
  return fraction.denominator === 1 ? `${sign}${p}` : `${sign}${p}/${fraction.denominator}`;
}
