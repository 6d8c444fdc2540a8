import { parseLink } from './link/link';
import type { DesignResult } from './result';

// The share link's module is state/link/; these names are what the rest of the app has always imported.

export { formatLink as formatHash, MAX_HASH_LENGTH, parseLink, stateLink, currentExtras, type LinkResult } from './link/link';
export { MAX_SWEEP } from './link/sweepKey';
export type { LinkExtras } from './link/extras';

/** Reads a share link (with or without '#'): the design, or a specific message saying what is wrong. */
export function parseHash(hash: string): DesignResult {
  const link = parseLink(hash);
  return link.ok ? { ok: true, design: link.design } : link;
}
