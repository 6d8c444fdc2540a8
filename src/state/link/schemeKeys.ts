import { quoted } from '../messages';
import { formatNumber } from '../numberText';
import type { Family, Scheme } from '../types';
import { readCustomScheme, writeCustomKeys } from '../custom/link';
import { readError, readNumber, readOk, type Read } from './read';

/** How one family's parameters are written in a link: the keys it reads besides family, and both directions. */
export interface FamilyKeys {
  readonly keys: readonly string[];
  read(get: (key: string) => string | undefined): Read<Scheme>;
  write(scheme: Scheme): readonly (readonly [key: string, text: string])[];
}

/** A family whose parameters are plain numbers: `required` must all be there, `optional` may be. */
function numericFamily(family: Family, required: readonly string[], optional: readonly string[] = []): FamilyKeys {
  const keys = [...required, ...optional];
  return {
    keys,
    read(get) {
      const scheme: Record<string, unknown> = { family };
      for (const key of keys) {
        if (optional.includes(key) && get(key) === undefined) continue;
        const read = readNumber(key, get(key));
        if (!read.ok) return read;
        scheme[key] = read.value;
      }
      return readOk(scheme as Scheme);
    },
    write(scheme) {
      const values = scheme as unknown as Record<string, number | undefined>;
      return keys.flatMap((key) => (values[key] === undefined ? [] : [[key, formatNumber(values[key])] as const]));
    },
  };
}

/**
 * Every family's link keys, in the order they are written. A new family (a custom mask, say) is declared here;
 * the type makes a family without link keys a compile error.
 */
export const FAMILY_KEYS: Readonly<Record<Family, FamilyKeys>> = {
  bspline: numericFamily('bspline', ['N', 'M']),
  pitolli: numericFamily('pitolli', ['h', 'N', 'M']),
  gpp: numericFamily('gpp', ['m', 'h'], ['l']),
  custom: {
    keys: ['M', 'a'],
    read: readCustomScheme,
    write: (scheme) => (scheme.family === 'custom' ? writeCustomKeys(scheme) : []),
  },
};

const FAMILIES = Object.keys(FAMILY_KEYS) as Family[];
const EXPECTED = `(expected ${FAMILIES.slice(0, -1).join(', ')} or ${FAMILIES[FAMILIES.length - 1]})`;

/** Every key any family reads: a link without `family` may hold none of them. */
export const SCHEME_KEYS: readonly string[] = [...new Set(FAMILIES.flatMap((family) => FAMILY_KEYS[family].keys))];

/** The family named by the link's `family` value, or a message listing the families. */
export function readFamily(text: string | undefined): Read<Family> {
  if (text === undefined) return readError(`family is missing ${EXPECTED}`);
  if (!Object.hasOwn(FAMILY_KEYS, text)) return readError(`unknown family ${quoted(text)} ${EXPECTED}`);
  return readOk(text as Family);
}
