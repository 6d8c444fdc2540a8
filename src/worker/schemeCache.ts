import { makeMask, schemeKey, type Scheme } from '../schemes/index';
import { cascadeIterate, limitExists, maskInfo, refinableValues, type MaskInfo } from '../core/index';
import type { BufferPool } from './bufferPool';
import type { SchemeSamples } from './curveFrame';
import { checkBudget, checkLevel, phiValueCount } from './requestGuard';
import { MAX_CACHED_MASK_INFOS } from '../core/budgets';

/** What a frame needs that depends only on the scheme and the φ level, not on the control points. */
export interface SchemeData extends SchemeSamples {
  readonly info: MaskInfo;
}

/** A small most-recently-used cache of SchemeData, so that a drag recomputes only the curve. */
export interface SchemeCache {
  get(scheme: Scheme, phiLevel: number): SchemeData;
  /** Computes the scheme's maskInfo ahead, for its next get(): false when it is known already. */
  analyse(scheme: Scheme): boolean;
  readonly size: number;
}

/** The mask and its exact φ samples (18) at phiLevel, which must fit the hard budget; φ into `pool`'s memory. */
export function schemeSamples(scheme: Scheme, phiLevel: number, pool?: BufferPool): SchemeSamples {
  const mask = makeMask(scheme);
  checkLevel(phiLevel, 'phiLevel');
  const values = phiValueCount(mask, phiLevel);
  checkBudget(values, `phiLevel ${phiLevel}`);
  const out = pool === undefined ? undefined : { x: pool.take(values / 2), y: pool.take(values / 2) };
  return { scheme, mask, phi: refinableValues(mask, phiLevel, { out }), phiLevel };
}

/** The mask, its maskInfo (or the `known` one of the same scheme) and its exact φ samples, computed once per scheme and φ level. */
export function computeSchemeData(scheme: Scheme, phiLevel: number, pool?: BufferPool, known?: MaskInfo): SchemeData {
  const samples = schemeSamples(scheme, phiLevel, pool);
  const info = known ?? maskInfo(samples.mask);
  // Without a limit there is no φ to sample: the φ chart shows the cascade at that level instead, diverging.
  if (limitExists(info)) return { ...samples, info };
  return { ...samples, phi: cascadeIterate(samples.mask, samples.phiLevel), info };
}

/**
 * A cache holding the `capacity` most recently used schemes, and the analyses of the MAX_CACHED_MASK_INFOS most recent
 * ones; failures are not cached. φ lives in `pool`'s memory.
 */
export function createSchemeCache(capacity = 8, pool?: BufferPool): SchemeCache {
  const entries = new Map<string, SchemeData>();
  const infos = new Map<string, MaskInfo>();
  const remember = (name: string, info: MaskInfo): void => {
    infos.delete(name);
    infos.set(name, info);
    if (infos.size > MAX_CACHED_MASK_INFOS) infos.delete(infos.keys().next().value!);
  };
  return {
    analyse(scheme) {
      const name = schemeKey(scheme);
      if (infos.has(name)) return false;
      remember(name, maskInfo(makeMask(scheme)));
      return true;
    },
    get(scheme, phiLevel) {
      const name = schemeKey(scheme);
      const key = `${name} phiLevel=${phiLevel}`;
      let data = entries.get(key);
      if (data) {
        entries.delete(key);
      } else {
        data = computeSchemeData(scheme, phiLevel, pool, infos.get(name));
        remember(name, data.info);
        if (entries.size >= capacity) {
          const oldest = entries.keys().next().value!;
          const { phi } = entries.get(oldest)!;
          entries.delete(oldest);
          pool?.give(phi.x.buffer as ArrayBuffer);
          pool?.give(phi.y.buffer as ArrayBuffer);
        }
      }
      entries.set(key, data);
      return data;
    },
    get size() {
      return entries.size;
    },
  };
}
