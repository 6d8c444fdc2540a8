import { t } from '../../i18n/catalog';

// customMask refuses with an English RangeError (core's package API); the editor says why in the page's language,
// knowing each refusal by its kind. One not listed is shown as the core wrote it.
const KINDS: readonly { readonly pattern: RegExp; readonly text: (m: RegExpMatchArray) => string }[] = [
  { pattern: /must hold at least 2 numbers, got (\d+)/, text: (m) => t('errors.custom.tooFew', { count: m[1]! }) },
  { pattern: /must hold at most (\d+) numbers for M = (\d+) \(φ's support at most (\d+) long\), got (\d+)/, text: (m) => t('errors.custom.support', { most: m[1]!, M: m[2]!, support: m[3]!, count: m[4]! }) },
  { pattern: /must hold at most (\d+) numbers, got (\d+)/, text: (m) => t('errors.custom.tooMany', { max: m[1]!, count: m[2]! }) },
  { pattern: /must be finite numbers; a_(\d+) is (\S+?)\.?$/, text: (m) => t('errors.custom.notFinite', { k: m[1]!, value: m[2]! }) },
];

/** A refusal of customMask in the page's language. */
export function maskRefusalText(refusal: string): string {
  for (const { pattern, text } of KINDS) {
    const match = refusal.match(pattern);
    if (match) return text(match);
  }
  return refusal;
}
