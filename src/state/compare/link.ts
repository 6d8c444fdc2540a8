import { pointCountError } from '../design';
import { formatNumber, parseNumberText } from '../numberText';
import { FAMILY_KEYS, schemeError, schemeParameters } from '../params';
import type { Result } from '../result';
import type { Design, Scheme } from '../types';

/*
 * The compare key of the share link names the second scheme in the words of the design's own keys, with ':' for
 * '=' and ',' for '&', so that it reads like the rest of the link:
 *
 *   #family=pitolli&h=0.5&N=2&M=2&compare=family:pitolli,h:0.5,N:2,M:3&closed=1&…
 *
 * A part without ':' continues the value before it (a list, such as a custom mask's coefficients).
 */

const FAMILIES = Object.keys(FAMILY_KEYS) as Scheme['family'][];

export const COMPARE_EXAMPLE = 'family:bspline,N:3,M:2';

type Read<T> = Result<{ readonly value: T }>;
const fail = (error: string): { ok: false; error: string } => ({ ok: false, error: `compare: ${error}` });
const quote = (text: string): string => `'${text.length > 24 ? `${text.slice(0, 24)}…` : text}'`;

/** The compare key's value for a scheme: family:pitolli,h:0.5,N:2,M:3. */
export function writeCompare(scheme: Scheme): string {
  return [`family:${scheme.family}`, ...schemeParameters(scheme).map(([key, value]) => `${key}:${formatNumber(value)}`)].join(',');
}

/** "family:pitolli,h:0.5" as key → value, refusing empty and duplicate keys. */
function splitParts(text: string): Read<Map<string, string>> {
  const parts = new Map<string, string>();
  let last: string | null = null;
  for (const raw of text.split(',')) {
    const part = raw.trim();
    const colon = part.indexOf(':');
    if (colon < 0) {
      if (last === null || part === '') return fail(`${quote(part)} is not key:value (expected e.g. compare=${COMPARE_EXAMPLE})`);
      parts.set(last, `${parts.get(last)!},${part}`);
      continue;
    }
    const key = part.slice(0, colon).trim();
    if (key === '') return fail(`${quote(part)} has no key before ':' (expected e.g. compare=${COMPARE_EXAMPLE})`);
    if (parts.has(key)) return fail(`duplicate key '${key}'`);
    parts.set(key, part.slice(colon + 1).trim());
    last = key;
  }
  return { ok: true, value: parts };
}

function readParam(key: string, text: string | undefined): Read<number> {
  if (text === undefined) return fail(`${key} is missing`);
  if (text === '') return fail(`${key} is empty (truncated link?)`);
  const value = parseNumberText(text);
  if (value === undefined || !Number.isFinite(value)) return fail(`${key} must be a finite number, got ${quote(text)}`);
  return { ok: true, value: value + 0 };
}

/** Reads the compare key's value: the second scheme, with every parameter in its range, or a specific message. */
export function readCompare(text: string): Read<Scheme> {
  if (text.trim() === '') return fail(`it is empty (expected e.g. compare=${COMPARE_EXAMPLE})`);
  const split = splitParts(text);
  if (!split.ok) return split;
  const parts = split.value;
  const family = parts.get('family');
  if (family === undefined) return fail(`family is missing (expected e.g. compare=${COMPARE_EXAMPLE})`);
  if (!(FAMILIES as string[]).includes(family)) return fail(`unknown family ${quote(family)} (expected ${FAMILIES.join(', ')})`);
  const allowed: readonly string[] = FAMILY_KEYS[family as Scheme['family']];
  for (const key of parts.keys()) {
    if (key !== 'family' && !allowed.includes(key)) return fail(`unknown key ${quote(key)} for family ${family} (expected ${allowed.join(', ')})`);
  }
  const values: Record<string, number> = {};
  for (const key of allowed) {
    if (family === 'gpp' && key === 'l' && !parts.has('l')) continue;
    const read = readParam(key, parts.get(key));
    if (!read.ok) return read;
    values[key] = read.value;
  }
  const scheme = { family, ...values } as Scheme;
  const error = schemeError(scheme);
  return error === null ? { ok: true, value: scheme } : fail(error);
}

/** The design with the link's compare scheme, or why that scheme cannot stand beside it (a message to show). */
export function withLinkCompare(design: Design, text: string | undefined): { readonly design: Design; readonly warning?: string } {
  if (text === undefined) return { design };
  const read = readCompare(text);
  const error = read.ok ? pointCountError(read.value, design.points.length, design.closed) : read.error;
  if (error === null && read.ok) return { design: { ...design, compare: read.value } };
  return { design, warning: `The link’s compare= was not applied, so the design opened in one editor: ${read.ok ? `compare: ${error}` : error}.` };
}
