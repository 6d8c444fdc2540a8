import { pointCountError } from '../design';
import { FAMILY_KEYS, readFamily } from '../link/schemeKeys';
import { schemeError } from '../params';
import type { Result } from '../result';
import type { Design, Scheme } from '../types';
import { t } from '../../i18n/catalog';

/*
 * The compare key of the share link names the second scheme in the words of the design's own keys, with ':' for
 * '=' and ',' for '&', so that it reads like the rest of the link:
 *
 *   #family=pitolli&h=0.5&N=2&M=2&compare=family:pitolli,h:0.5,N:2,M:3&closed=1&…
 *
 * A part without ':' continues the value before it (a list, such as a custom mask's coefficients a:1/4,3/4,…).
 */

export const COMPARE_EXAMPLE = 'family:bspline,N:3,M:2';

type Read<T> = Result<{ readonly value: T }>;
const fail = (error: string): { ok: false; error: string } => ({ ok: false, error: `compare: ${error}` });
const quote = (text: string): string => `'${text.length > 24 ? `${text.slice(0, 24)}…` : text}'`;

/** The compare key's value for a scheme: family:pitolli,h:0.5,N:2,M:3. */
export function writeCompare(scheme: Scheme): string {
  return [`family:${scheme.family}`, ...FAMILY_KEYS[scheme.family].write(scheme).map(([key, text]) => `${key}:${text}`)].join(',');
}

/** "family:pitolli,h:0.5" as key → value, refusing empty and duplicate keys. */
function splitParts(text: string): Read<Map<string, string>> {
  const parts = new Map<string, string>();
  let last: string | null = null;
  for (const raw of text.split(',')) {
    const part = raw.trim();
    const colon = part.indexOf(':');
    if (colon < 0) {
      if (last === null || part === '') return fail(t('refuse.compare.notKeyValue', { part: quote(part), example: COMPARE_EXAMPLE }));
      parts.set(last, `${parts.get(last)!},${part}`);
      continue;
    }
    const key = part.slice(0, colon).trim();
    if (key === '') return fail(t('refuse.compare.noKey', { part: quote(part), example: COMPARE_EXAMPLE }));
    if (parts.has(key)) return fail(t('refuse.compare.duplicate', { key }));
    parts.set(key, part.slice(colon + 1).trim());
    last = key;
  }
  return { ok: true, value: parts };
}

/** Reads the compare key's value: the second scheme, with every parameter in its range, or a specific message. */
export function readCompare(text: string): Read<Scheme> {
  if (text.trim() === '') return fail(t('refuse.compare.empty', { example: COMPARE_EXAMPLE }));
  const split = splitParts(text);
  if (!split.ok) return split;
  const parts = split.value;
  if (!parts.has('family')) return fail(t('refuse.compare.noFamily', { example: COMPARE_EXAMPLE }));
  const family = readFamily(parts.get('family'));
  if (!family.ok) return fail(family.error);
  const { keys, read } = FAMILY_KEYS[family.value];
  for (const key of parts.keys()) {
    if (key !== 'family' && !keys.includes(key)) return fail(t('refuse.compare.unknownKey', { key: quote(key), family: family.value, keys: keys.join(', ') }));
  }
  const scheme = read((key) => parts.get(key));
  if (!scheme.ok) return fail(scheme.error);
  const error = schemeError(scheme.value);
  return error === null ? { ok: true, value: scheme.value } : fail(error);
}

/** The design with the link's compare scheme, or why that scheme cannot stand beside it (a message to show). */
export function withLinkCompare(design: Design, text: string | undefined): { readonly design: Design; readonly warning?: string } {
  if (text === undefined) return { design };
  const read = readCompare(text);
  const error = read.ok ? pointCountError(read.value, design.points.length, design.closed) : read.error;
  if (error === null && read.ok) return { design: { ...design, compare: read.value } };
  return { design, warning: t('link.compareNotApplied', { error: read.ok ? t('design.compare', { error: error ?? '' }) : error ?? '' }) };
}
