import type { Result } from '../result';
import type { Design } from '../types';
import { parseLink } from './link';

/** A design read from a link, and what of the link was left out of it (a malformed compare key). */
export type DesignLinkResult = Result<{ readonly design: Design; readonly warning?: string }>;

/** Reads a share link (with or without '#') for its design alone: the design (and what of it was not applied), or a specific message. */
export function parseDesignLink(hash: string): DesignLinkResult {
  const link = parseLink(hash);
  if (!link.ok) return link;
  return link.warning === undefined ? { ok: true, design: link.design } : { ok: true, design: link.design, warning: link.warning };
}
