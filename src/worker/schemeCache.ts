import { maskInfo, makeMask, refinableValues, type Mask, type MaskInfo, type MaskSource, type Samples } from '../core/index';
import { largestLevel, phiValueCount } from './levelCap';

/** What a frame needs that depends only on the scheme and the φ level, not on the control points. */
export interface SchemeData {
  readonly mask: Mask;
  readonly info: MaskInfo;
  readonly phi: Samples;
  /** The φ level actually sampled: lower than asked when the cap on work was hit. */
  readonly phiLevel: number;
}

/** A small most-recently-used cache of SchemeData, so that a drag recomputes only the curve. */
export interface SchemeCache {
  get(scheme: MaskSource, phiLevel: number): SchemeData;
  readonly size: number;
}

/** A text key naming every parameter of the scheme; equal keys mean equal masks. */
export function schemeKey(scheme: MaskSource): string {
  switch (scheme.family) {
    case 'bspline':
      return `bspline N=${scheme.N} M=${scheme.M}`;
    case 'pitolli':
      return `pitolli h=${scheme.h} N=${scheme.N} M=${scheme.M}`;
    case 'gpp':
      return `gpp m=${scheme.m} h=${scheme.h} l=${scheme.l ?? '-'}`;
    default:
      throw new RangeError(`scheme.family must be 'bspline', 'pitolli' or 'gpp', got ${String((scheme as { family: unknown }).family)}.`);
  }
}

/** The mask, its maskInfo and its exact φ samples (18), computed once per scheme and φ level. */
export function computeSchemeData(scheme: MaskSource, phiLevel: number): SchemeData {
  const mask = makeMask(scheme);
  const level = largestLevel(phiLevel, 'phiLevel', (j) => phiValueCount(mask, j));
  return { mask, info: maskInfo(mask), phi: refinableValues(mask, level), phiLevel: level };
}

/** A cache holding the `capacity` most recently used schemes; failures are not cached. */
export function createSchemeCache(capacity = 8): SchemeCache {
  const entries = new Map<string, SchemeData>();
  return {
    get(scheme, phiLevel) {
      const key = `${schemeKey(scheme)} phiLevel=${phiLevel}`;
      let data = entries.get(key);
      if (data) {
        entries.delete(key);
      } else {
        data = computeSchemeData(scheme, phiLevel);
        if (entries.size >= capacity) entries.delete(entries.keys().next().value!);
      }
      entries.set(key, data);
      return data;
    },
    get size() {
      return entries.size;
    },
  };
}
