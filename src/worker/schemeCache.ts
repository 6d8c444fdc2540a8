import { cascadeIterate, limitExists, maskInfo, makeMask, refinableValues, type MaskInfo, type MaskSource } from '../core/index';
import type { SchemeSamples } from './curveFrame';
import { largestLevel, phiValueCount } from './levelCap';

/** What a frame needs that depends only on the scheme and the φ level, not on the control points. */
export interface SchemeData extends SchemeSamples {
  readonly info: MaskInfo;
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
    case 'custom':
      return `custom M=${scheme.M} a=${scheme.a.join(',')}`;
    default:
      throw new RangeError(`scheme.family must be 'bspline', 'pitolli' or 'gpp', got ${String((scheme as { family: unknown }).family)}.`);
  }
}

/** The mask and its exact φ samples (18) at phiLevel, or the highest level under the cap. */
export function schemeSamples(scheme: MaskSource, phiLevel: number): SchemeSamples {
  const mask = makeMask(scheme);
  const level = largestLevel(phiLevel, 'phiLevel', (j) => phiValueCount(mask, j));
  return { scheme, mask, phi: refinableValues(mask, level), phiLevel: level, phiCapped: level < phiLevel };
}

/** The mask, its maskInfo and its exact φ samples, computed once per scheme and φ level. */
export function computeSchemeData(scheme: MaskSource, phiLevel: number): SchemeData {
  const samples = schemeSamples(scheme, phiLevel);
  const info = maskInfo(samples.mask);
  // Without a limit there is no φ to sample: the φ chart shows the cascade at that level instead, diverging.
  if (limitExists(info)) return { ...samples, info };
  return { ...samples, phi: cascadeIterate(samples.mask, samples.phiLevel), info };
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
