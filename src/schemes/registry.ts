import { makeMask as memoisedMask, type Mask } from '../core/index';
import { bspline, type BsplineScheme } from './bspline';
import { custom, type CustomScheme } from './custom';
import { fourpoint, type FourPointScheme } from './fourpoint';
import { gpp, type GppScheme } from './gpp';
import { pitolli, type PitolliScheme } from './pitolli';
import type { Choice, Family, SchemeBase } from './types';

/** A scheme as the user chose it: one family's id and its parameters. A new family adds its type here. */
export type Scheme = BsplineScheme | PitolliScheme | GppScheme | CustomScheme | FourPointScheme;
export type FamilyId = Scheme['family'];

/** Every family, in the order the Scheme selector offers them. A new family is registered here, once. */
const FAMILIES: readonly Family<never>[] = [bspline, pitolli, gpp, fourpoint, custom] as unknown as readonly Family<never>[];

const byId = new Map<string, Family<Scheme>>(FAMILIES.map((family) => [family.id, family as unknown as Family<Scheme>]));

export const FAMILY_IDS: readonly FamilyId[] = FAMILIES.map((family) => family.id as FamilyId);

export function isFamilyId(text: string): text is FamilyId {
  return byId.has(text);
}

/** The family that a scheme belongs to; a RangeError naming the families for any other. */
export function familyOf(scheme: SchemeBase): Family<Scheme> {
  if (typeof scheme !== 'object' || scheme === null) throw new RangeError(`scheme must be an object { family, … }, got ${String(scheme)}.`);
  const family = byId.get(scheme.family);
  if (family === undefined) throw new RangeError(`scheme.family must be one of ${FAMILY_IDS.join(', ')}, got ${String(scheme.family)}.`);
  return family;
}

/** Every entry of the Scheme selector, in order. */
export const CHOICES: readonly Choice<Scheme>[] = FAMILIES.flatMap((family) => (family as unknown as Family<Scheme>).choices);

/** The selector entry that a scheme belongs to. */
export function choiceOf(scheme: Scheme): string {
  return familyOf(scheme).choices.find((choice) => choice.owns(scheme))!.id;
}

export function choiceById(id: string): Choice<Scheme> | undefined {
  return CHOICES.find((choice) => choice.id === id);
}

/** The canonical key of a scheme: its family and every parameter, in the family's field order; equal keys mean equal masks. */
export function schemeKey(scheme: Scheme): string {
  const values = scheme as unknown as Record<string, unknown>;
  const fields = familyOf(scheme).fields.map((field) => {
    const value = values[field.name];
    return `${field.name}=${Array.isArray(value) ? value.join(',') : value === undefined ? '-' : String(value)}`;
  });
  return [scheme.family, ...fields].join(' ');
}

/**
 * The scheme's mask, with the family's total-positivity theorem attached for maskInfo: core's memoised makeMask,
 * keyed on the canonical key, with the family's builder. The mask is shared, so callers must not write into it.
 * Throws RangeError for parameters the mask cannot take.
 */
export function makeMask(scheme: Scheme): Mask {
  const family = familyOf(scheme);
  return memoisedMask(schemeKey(scheme), () => {
    const built = family.mask(scheme);
    const verdict = family.verdict(scheme);
    return verdict === null ? built : { ...built, known: { ...built.known, totalPositivity: verdict } };
  });
}
