import type { NamedMessage } from '../i18n/catalog';

// The core refuses interpolated ends with an English RangeError (its package API); the page says why in its own
// language, so each refusal is known here by its kind. A refusal not listed still gets a translated, vaguer reason.
const KINDS: readonly { readonly pattern: RegExp; readonly message: (match: RegExpMatchArray) => NamedMessage }[] = [
  { pattern: /φ is the box/, message: () => ({ key: 'errors.ends.box' }) },
  { pattern: /support( K\/\(M−1\))? is not a whole number of steps/, message: () => ({ key: 'errors.ends.support' }) },
  { pattern: /needs a totally positive φ/, message: () => ({ key: 'errors.ends.notTp' }) },
  { pattern: /needs at least (\d+) control points, got (\d+)/, message: (m) => ({ key: 'errors.ends.tooFew', params: { min: m[1]!, n: m[2]! } }) },
  { pattern: /cannot be computed accurately/, message: () => ({ key: 'errors.ends.accuracy' }) },
  { pattern: /end coefficients a_0 and a_K must be nonzero/, message: () => ({ key: 'errors.ends.endCoefficients' }) },
  { pattern: /support L must be at most (\d+)/, message: (m) => ({ key: 'errors.ends.supportTooLong', params: { max: m[1]! } }) },
];

/** Why interpolated ends could not be had, from the core's refusal, as a message of the catalog. */
export function endsFallbackMessage(refusal: string): NamedMessage {
  for (const { pattern, message } of KINDS) {
    const match = refusal.match(pattern);
    if (match) return message(match);
  }
  return { key: 'errors.ends.other' };
}
