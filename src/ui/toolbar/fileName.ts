import { schemeParameters } from '../../state/params';
import type { Scheme } from '../../state/types';
import { MAX_SLUG_LENGTH } from '../../core/budgets';

/** Free text as a portable file-name part: lower-case letters, digits, '.', '_' and '-', never empty. */
export function slug(text: string): string {
  const cleaned = text
    .normalize('NFKD')
    .replace(/[\u0300-\u036f]/g, '')
    .toLowerCase()
    .replace(/[^a-z0-9._-]+/g, '-')
    .replace(/-{2,}/g, '-')
    .replace(/^[-.]+|[-.]+$/g, '')
    .slice(0, MAX_SLUG_LENGTH)
    .replace(/[-.]+$/, '');
  return cleaned === '' ? 'design' : cleaned;
}

/** The stem of an exported file, named after its scheme: 'ripplet-pitolli-h0.5-N2-M3'. */
export function designFileStem(scheme: Scheme): string {
  // The parameter letters keep their case: N and M are the papers' names, and m differs from M.
  const params = schemeParameters(scheme).map(([name, value]) => `${name}${String(value === 0 ? 0 : value)}`);
  return ['ripplet', scheme.family, ...params].join('-');
}

/** The full file name for an export: the stem and the extension, e.g. 'ripplet-bspline-N2-M2.svg'. */
export function exportFileName(scheme: Scheme, extension: 'json' | 'svg' | 'png'): string {
  return `${designFileStem(scheme)}.${extension}`;
}

/** A file's name in a message, quoted, and cut short when long: 'shapes.json'. */
export function quotedFileName(name: string): string {
  return `'${name.length > 60 ? `${name.slice(0, 60)}…` : name}'`;
}
