import type { Result } from '../../core/index';
import { parseNumberText } from '../numberText';
import type { Scheme } from '../types';
import { coefficientText, parseCoefficients } from './coefficients';

type Custom = Extract<Scheme, { family: 'custom' }>;
type Read<T> = Result<{ readonly value: T }>;

/** A custom mask's link keys, as in family=custom&M=2&a=-1/16,0,9/16,1,9/16,0,-1/16: exact fractions where they are. */
export function writeCustomKeys(scheme: Custom): (readonly [key: string, text: string])[] {
  return [['M', String(scheme.M)], ['a', scheme.a.map(coefficientText).join(',')]];
}

/** The custom scheme of a link's M and a; their ranges and the sum rule are checked afterwards (schemeError). */
export function readCustomScheme(get: (key: string) => string | undefined): Read<Custom> {
  const mText = get('M');
  if (mText === undefined) return { ok: false, error: 'M is missing (the dilation of the custom mask)' };
  const M = parseNumberText(mText);
  if (M === undefined || !Number.isFinite(M)) return { ok: false, error: `M must be a finite number, got '${mText.slice(0, 24)}'` };
  const aText = get('a');
  if (aText === undefined) return { ok: false, error: 'a is missing (the coefficients, e.g. a=-1/16,0,9/16,1,9/16,0,-1/16)' };
  const a = parseCoefficients(aText);
  if (!a.ok) return { ok: false, error: `a: ${a.error}` };
  return { ok: true, value: { family: 'custom', M, a: a.value } };
}
