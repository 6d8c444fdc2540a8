import { makeMask } from '../core/index';
import { customFrom, CUSTOM_PRESETS } from './custom/presets';
import { clause } from './messages';
import { formatNumber, parseNumberText } from './numberText';
import type { Scheme, SchemeChoice } from './types';
import type { Result } from './result';

export type ParamName = 'h' | 'N' | 'M' | 'm' | 'l';

/** One slider and number box: its range, its step, and a note on what the papers prove. */
export interface ParamSpec {
  readonly name: ParamName;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly integer: boolean;
  /** A strict lower bound (GPP h): values must exceed it; `min` is then the first slider step above it. */
  readonly above?: number;
  readonly note?: string;
}

const HALF_STEP = 0.01;

const whole = (name: ParamName, min: number, max: number, note?: string): ParamSpec =>
  note === undefined ? { name, min, max, step: 1, integer: true } : { name, min, max, step: 1, integer: true, note };

/** The bound that GPP h must exceed: m − 1 for (16), m − 2 + log2(1 + 2^(l−1)) for (20). */
export function gppBound(m: number, l?: number): number {
  return l === undefined ? m - 1 : m - 2 + Math.log2(1 + 2 ** (l - 1));
}

/** The first multiple of 0.01 strictly above the GPP bound: the lowest h the slider offers. */
export function gppMinimumH(m: number, l?: number): number {
  const bound = gppBound(m, l);
  let h = (Math.floor(bound * 100 + 1e-9) + 1) / 100;
  if (!(h > bound)) h = (Math.round(h * 100) + 1) / 100;
  return h;
}

function gppH(m: number, l?: number): ParamSpec {
  const bound = gppBound(m, l);
  const note = l === undefined ? 'h > m − 1' : 'h > m − 2 + log2(1 + 2^(l−1))';
  return { name: 'h', min: gppMinimumH(m, l), max: Math.round((bound + 4) * 100) / 100, step: HALF_STEP, integer: false, above: bound, note };
}

/** The scheme's parameters in display order, with the ranges the UI offers and validation enforces. */
export function paramSpecs(scheme: Scheme): ParamSpec[] {
  switch (scheme.family) {
    case 'bspline':
      return [whole('N', 0, 12), whole('M', 2, 5)];
    case 'pitolli':
      return [
        { name: 'h', min: -0.5, max: 2, step: HALF_STEP, integer: false, note: 'proven totally positive for 0 ≤ h ≤ 1 (M = 2: 0 < h < 2, via GPP)' },
        whole('N', 2, 12),
        whole('M', 2, 3, 'M = 2 or 3 only'),
      ];
    case 'gpp':
      if (scheme.l === undefined) return [whole('m', 2, 10), gppH(scheme.m)];
      return [whole('m', 4, 10), gppH(scheme.m, scheme.l), { name: 'l', min: -2, max: 6, step: 0.1, integer: false }];
    case 'custom':
      return [whole('M', 2, 5, 'the coefficients must keep the sum rule for this M')];
  }
}

/** The value of one parameter of the scheme, or undefined when the scheme has no such parameter. */
export function paramValue(scheme: Scheme, name: ParamName): number | undefined {
  switch (scheme.family) {
    case 'bspline':
      return name === 'N' ? scheme.N : name === 'M' ? scheme.M : undefined;
    case 'pitolli':
      return name === 'h' ? scheme.h : name === 'N' ? scheme.N : name === 'M' ? scheme.M : undefined;
    case 'gpp':
      return name === 'm' ? scheme.m : name === 'h' ? scheme.h : name === 'l' ? scheme.l : undefined;
    case 'custom':
      return name === 'M' ? scheme.M : undefined;
  }
}

/** The scheme with one parameter replaced, or undefined when the scheme has no such parameter. */
export function withParam(scheme: Scheme, name: ParamName, value: number): Scheme | undefined {
  if (paramValue(scheme, name) === undefined) return undefined;
  return { ...scheme, [name]: value } as Scheme;
}

/** "N must be a whole number from 2 to 12": the allowed range of one parameter, in words. */
export function rangeText(spec: ParamSpec): string {
  if (spec.integer) return `${spec.name} must be a whole number from ${spec.min} to ${spec.max}`;
  if (spec.above !== undefined) {
    return `${spec.name} must be a number greater than ${formatNumber(Number(spec.above.toPrecision(6)))} and at most ${formatNumber(spec.max)}`;
  }
  return `${spec.name} must be a number from ${formatNumber(spec.min)} to ${formatNumber(spec.max)}`;
}

/** Why a value is outside the parameter's range, or null when it is inside. */
export function valueError(spec: ParamSpec, value: number): string | null {
  const range = rangeText(spec);
  if (Number.isNaN(value)) return `${range}; NaN is not a number`;
  if (!Number.isFinite(value)) return `${range}; ${String(value)} is not finite`;
  if (spec.integer && !Number.isInteger(value)) return `${range}; ${formatNumber(value)} is not whole`;
  const low = spec.above === undefined ? value < spec.min : !(value > spec.above);
  if (low) return `${range}; ${formatNumber(value)} is too small`;
  if (value > spec.max) return `${range}; ${formatNumber(value)} is too large`;
  return null;
}

/** Reads a number box: the value, or a message naming the parameter and its allowed range. */
export function parseParamInput(
  scheme: Scheme,
  name: ParamName,
  text: string,
): Result<{ readonly value: number }> {
  const spec = paramSpecs(scheme).find((s) => s.name === name);
  if (spec === undefined) return { ok: false, error: `the ${choiceOf(scheme)} scheme has no parameter ${name}` };
  if (text.trim() === '') return { ok: false, error: `${rangeText(spec)}; the box is empty` };
  const value = parseNumberText(text);
  if (value === undefined) {
    const shown = text.length > 20 ? `${text.slice(0, 20)}…` : text;
    return { ok: false, error: `${rangeText(spec)}; '${shown}' is not a number` };
  }
  const error = valueError(spec, value);
  return error === null ? { ok: true, value } : { ok: false, error };
}

/**
 * Why the scheme cannot be used, or null. Parameters with a fixed range are checked first (whole numbers
 * before real ones), so that no huge mask is ever built and a bound that depends on another parameter (GPP h
 * above m − 2 + log2(1 + 2^(l−1))) is never blamed for that parameter's value; then makeMask gives its own
 * message; then the dependent bounds.
 */
export function schemeError(scheme: Scheme): string | null {
  const specs = paramSpecs(scheme);
  const check = (which: (spec: ParamSpec) => boolean): string | null => {
    for (const spec of specs) {
      if (!which(spec)) continue;
      const error = valueError(spec, paramValue(scheme, spec.name) ?? Number.NaN);
      if (error !== null) return error;
    }
    return null;
  };
  const fixedError = check((spec) => spec.integer) ?? check((spec) => !spec.integer && spec.above === undefined);
  if (fixedError !== null) return fixedError;
  try {
    makeMask(scheme);
  } catch (error) {
    if (error instanceof RangeError) return clause(error.message);
    throw error;
  }
  return check((spec) => spec.above !== undefined);
}

/** Which entry of the Scheme selector the scheme belongs to. */
export function choiceOf(scheme: Scheme): SchemeChoice {
  if (scheme.family === 'gpp') return scheme.l === undefined ? 'gpp' : 'gpp-l';
  return scheme.family;
}

const clamp = (x: number, min: number, max: number): number => Math.min(max, Math.max(min, x));
// 2^(m − h) picks up rounding noise such as 0.30000000000000004; twelve digits give back the h_P the user typed.
const tidy = (x: number): number => Number(x.toPrecision(12));

function convert(current: Scheme, choice: SchemeChoice): Scheme {
  // A custom mask starts from the current family's mask; leaving one starts the family afresh.
  if (choice === 'custom') return customFrom(current);
  if (current.family === 'custom') return FALLBACK[choice];
  const degree = current.family === 'gpp' ? current.m : current.N;
  const dyadic = current.family === 'gpp' || current.M === 2;
  switch (choice) {
    case 'bspline':
      return { family: 'bspline', N: clamp(degree, 0, 12), M: current.family === 'gpp' ? 2 : current.M };
    case 'pitolli':
      // GPP (m, h) is Pitolli N = m, M = 2, h_P = 2^(m−h); h = 1 is the B-spline itself.
      if (current.family === 'gpp' && current.l === undefined) return { family: 'pitolli', h: tidy(2 ** (current.m - current.h)), N: current.m, M: 2 };
      return { family: 'pitolli', h: current.family === 'gpp' ? 0.5 : 1, N: clamp(degree, 2, 12), M: dyadic ? 2 : current.M === 3 ? 3 : 2 };
    case 'gpp': {
      const m = clamp(degree, 2, 10);
      if (current.family === 'pitolli' && current.M === 2 && current.h > 0 && current.h < 2) {
        return { family: 'gpp', m, h: m - Math.log2(current.h) };
      }
      if (current.family === 'gpp') return { family: 'gpp', m, h: current.h > gppBound(m) ? current.h : m };
      return { family: 'gpp', m, h: m };
    }
    case 'gpp-l': {
      const m = clamp(degree, 4, 10);
      // h = m with l = 2 is the B-spline of degree m.
      return { family: 'gpp', m, h: current.family === 'gpp' && current.h > gppBound(m, 2) ? current.h : m, l: 2 };
    }
  }
}

const FALLBACK: Record<SchemeChoice, Scheme> = {
  bspline: { family: 'bspline', N: 3, M: 2 },
  pitolli: { family: 'pitolli', h: 0.5, N: 2, M: 3 },
  gpp: { family: 'gpp', m: 3, h: 3 },
  'gpp-l': { family: 'gpp', m: 4, h: 4, l: 2 },
  custom: CUSTOM_PRESETS[0]!.scheme,
};

/**
 * The scheme the selector switches to, keeping what it can: Pitolli M = 2 with 0 < h_P < 2 and GPP (m, h)
 * are the same mask with h_GPP = m − log2(h_P); otherwise degree and dilation carry over where valid.
 */
export function schemeForChoice(current: Scheme, choice: SchemeChoice): Scheme {
  if (choiceOf(current) === choice) return current;
  const next = convert(current, choice);
  if (schemeError(next) === null) return next;
  if (next.family === 'gpp') {
    const spec = paramSpecs(next).find((s) => s.name === 'h');
    if (spec !== undefined) {
      const h = { ...next, h: clamp(next.h, spec.min, spec.max) };
      if (schemeError(h) === null) return h;
    }
  }
  return FALLBACK[choice];
}

/** The scheme's parameters in display order, as [name, value] pairs (the order the link writes them in). */
export function schemeParameters(scheme: Scheme): [ParamName, number][] {
  switch (scheme.family) {
    case 'bspline':
      return [['N', scheme.N], ['M', scheme.M]];
    case 'pitolli':
      return [['h', scheme.h], ['N', scheme.N], ['M', scheme.M]];
    case 'gpp':
      return scheme.l === undefined ? [['m', scheme.m], ['h', scheme.h]] : [['m', scheme.m], ['h', scheme.h], ['l', scheme.l]];
    case 'custom':
      return [['M', scheme.M]];
  }
}
