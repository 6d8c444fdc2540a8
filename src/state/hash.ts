import { parseLink } from './link/link';
import type { Result } from './result';
import type { Design } from './types';

// The share link's module is state/link/; these names are what the rest of the app has always imported.

export { formatLink as formatHash, MAX_HASH_LENGTH, parseLink, stateLink, currentExtras, type LinkResult } from './link/link';
export { MAX_SWEEP } from './link/sweepKey';
export type { LinkExtras } from './link/extras';

/** A design read from a link, and what of the link was left out of it (a malformed compare key). */
export type HashResult = Result<{ readonly design: Design; readonly warning?: string }>;

/** Reads a share link (with or without '#'): the design (and what of it was not applied), or a specific message. */
export function parseHash(hash: string): HashResult {
  const link = parseLink(hash);
  if (!link.ok) return link;
  return link.warning === undefined ? { ok: true, design: link.design } : { ok: true, design: link.design, warning: link.warning };
}
