import type { Complex } from '../../core/index';
import { t } from '../../i18n/catalog';
import { localNumber } from '../format/localNumber';

/** Whether a root lies in the open left half-plane; one within rounding of the imaginary axis does not (as in core). */
export function inLeftHalfPlane(z: Complex): boolean {
  return z.re < -1e-9 * Math.max(1, Math.hypot(z.re, z.im));
}

/** A root as "−0.2679", "−0.5 + 0.866i" or "0.25 − i", to four significant digits. */
export function complexText(z: Complex): string {
  const tiny = 1e-12 * Math.max(1, Math.hypot(z.re, z.im));
  const re = Math.abs(z.re) <= tiny ? 0 : z.re;
  const im = Math.abs(z.im) <= tiny ? 0 : z.im;
  if (im === 0) return localNumber(re);
  const imaginary = `${Math.abs(im) === 1 ? '' : localNumber(Math.abs(im))}i`;
  if (re === 0) return `${im < 0 ? '−' : ''}${imaginary}`;
  return `${localNumber(re)} ${im < 0 ? '−' : '+'} ${imaginary}`;
}

/**
 * What the roots say, in words: how many, whether all lie in Re z < 0 (q Hurwitz), and how many went to ∞
 * when q's top coefficients vanish (q has `length` coefficients, so length − 1 roots counted with ∞).
 */
export function rootsCaption(roots: readonly Complex[], length: number): string {
  const n = roots.length;
  const atInfinity = Math.max(0, length - 1 - n);
  const infinity = atInfinity === 0 ? '' : t('properties.atInfinity', { count: atInfinity });
  if (n === 0) return t('properties.constant', { infinity });
  const right = roots.filter((z) => !inLeftHalfPlane(z)).length;
  const verdict =
    right === 0
      ? t('properties.hurwitz', { count: n })
      : t('properties.notHurwitz', { count: right });
  return t('properties.caption', { count: n, verdict, infinity });
}
