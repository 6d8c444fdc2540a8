import { FAMILY_IDS, familyOf, isFamilyId, type Field } from '../../schemes/index';
import { parseCoefficients, coefficientText } from '../custom/coefficients';
import { quoted } from '../messages';
import { formatNumber } from '../numberText';
import type { Family, Scheme } from '../types';
import { readError, readNumber, readOk, type Read } from './read';
import { t } from '../../i18n/catalog';

/** How one family's parameters are written in a link: the keys it reads besides family, and both directions. */
export interface FamilyKeys {
  readonly keys: readonly string[];
  read(get: (key: string) => string | undefined): Read<Scheme>;
  write(scheme: Scheme): readonly (readonly [key: string, text: string])[];
}

const missing = (field: Field): string => (field.hint === undefined ? t('link.missing', { name: field.name }) : t('link.missingHint', { name: field.name, hint: t(field.hint) }));

function readField(field: Field, text: string): Read<number | number[]> {
  if (field.kind === 'number') return readNumber(field.name, text);
  const list = parseCoefficients(text);
  return list.ok ? readOk(list.value) : readError(`${field.name}: ${list.error}`);
}

function writeField(field: Field, value: unknown): string | undefined {
  if (value === undefined) return undefined;
  return field.kind === 'numbers' ? (value as readonly number[]).map(coefficientText).join(',') : formatNumber(value as number);
}

/**
 * A family's link keys, from the fields its module declares (src/schemes): numbers in their shortest exact form,
 * lists as exact fractions where they are (family=custom&M=2&a=-1/16,0,9/16,1,9/16,0,-1/16).
 */
export function familyKeys(family: Family): FamilyKeys {
  const fields = familyOf({ family }).fields;
  return {
    keys: fields.map((field) => field.name),
    read(get) {
      const scheme: Record<string, unknown> = { family };
      for (const field of fields) {
        const text = get(field.name);
        if (text === undefined) {
          if (field.optional) continue;
          return readError(missing(field));
        }
        const read = readField(field, text);
        if (!read.ok) return read;
        scheme[field.name] = read.value;
      }
      return readOk(scheme as unknown as Scheme);
    },
    write(scheme) {
      const values = scheme as unknown as Record<string, unknown>;
      return fields.flatMap((field) => {
        const text = writeField(field, values[field.name]);
        return text === undefined ? [] : [[field.name, text] as const];
      });
    },
  };
}

/** Every family's link keys, in the order the registry lists the families. */
export const FAMILY_KEYS: Readonly<Record<Family, FamilyKeys>> = Object.fromEntries(
  FAMILY_IDS.map((family) => [family, familyKeys(family)]),
) as Record<Family, FamilyKeys>;

const families = (): string => `${FAMILY_IDS.slice(0, -1).join(', ')} ${t('link.or')} ${FAMILY_IDS[FAMILY_IDS.length - 1]}`;

/** Every key any family reads: a link without `family` may hold none of them. */
export const SCHEME_KEYS: readonly string[] = [...new Set(FAMILY_IDS.flatMap((family) => FAMILY_KEYS[family].keys))];

/** The family named by the link's `family` value, or a message listing the families. */
export function readFamily(text: string | undefined): Read<Family> {
  if (text === undefined) return readError(t('link.familyMissing', { families: families() }));
  if (!isFamilyId(text)) return readError(t('link.unknownFamily', { family: quoted(text), families: families() }));
  return readOk(text);
}
