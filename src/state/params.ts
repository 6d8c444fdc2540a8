import { choiceById, choiceOf, familyOf, makeMask, type ParamName, type ParamSpec } from '../schemes/index';
import { clause } from './messages';
import { formatNumber, parseNumberText } from './numberText';
import type { Scheme } from './types';
import type { Result } from './result';
import { decimalMark, t } from '../i18n/catalog';
import { coreErrorText } from '../i18n/coreErrors';

export type { ParamName, ParamSpec };
export { choiceOf };

/** The scheme's parameters in display order, with the ranges the UI offers and validation enforces. */
export function paramSpecs(scheme: Scheme): ParamSpec[] {
  return familyOf(scheme).params(scheme);
}

/** The value of one parameter of the scheme, or undefined when the scheme has no such parameter. */
export function paramValue(scheme: Scheme, name: ParamName): number | undefined {
  if (!paramSpecs(scheme).some((spec) => spec.name === name)) return undefined;
  const value = (scheme as unknown as Record<string, unknown>)[name];
  return typeof value === 'number' ? value : undefined;
}

/** The scheme with one parameter replaced, or undefined when the scheme has no such parameter. */
export function withParam(scheme: Scheme, name: ParamName, value: number): Scheme | undefined {
  if (paramValue(scheme, name) === undefined) return undefined;
  return { ...scheme, [name]: value } as Scheme;
}

/** A bound or a value in a message: its shortest exact digits, with the locale's decimal mark (English: as is). */
function shown(value: number): string {
  const text = formatNumber(value);
  const mark = decimalMark();
  return mark === '.' ? text : text.replace('.', mark).replace(/^-/, '−');
}

/** "N must be a whole number from 2 to 12": the allowed range of one parameter, in words. */
export function rangeText(spec: ParamSpec): string {
  if (spec.integer) return t('refuse.range.whole', { name: spec.name, min: String(spec.min), max: String(spec.max) });
  if (spec.above !== undefined) {
    return t('refuse.range.above', { name: spec.name, min: shown(Number(spec.above.toPrecision(6))), max: shown(spec.max) });
  }
  return t('refuse.range.between', { name: spec.name, min: shown(spec.min), max: shown(spec.max) });
}

/** Why a value is outside the parameter's range, or null when it is inside. */
export function valueError(spec: ParamSpec, value: number): string | null {
  const range = rangeText(spec);
  if (Number.isNaN(value)) return t('refuse.value.nan', { range });
  if (!Number.isFinite(value)) return t('refuse.value.infinite', { range, value: String(value) });
  if (spec.integer && !Number.isInteger(value)) return t('refuse.value.notWhole', { range, value: shown(value) });
  const low = spec.above === undefined ? value < spec.min : !(value > spec.above);
  if (low) return t('refuse.value.small', { range, value: shown(value) });
  if (value > spec.max) return t('refuse.value.large', { range, value: shown(value) });
  return null;
}

/** Reads a number box: the value, or a message naming the parameter and its allowed range. */
export function parseParamInput(
  scheme: Scheme,
  name: ParamName,
  text: string,
): Result<{ readonly value: number }> {
  const spec = paramSpecs(scheme).find((s) => s.name === name);
  if (spec === undefined) return { ok: false, error: t('refuse.param.none', { scheme: choiceOf(scheme), name }) };
  if (text.trim() === '') return { ok: false, error: t('refuse.value.empty', { range: rangeText(spec) }) };
  const value = parseNumberText(text);
  if (value === undefined) {
    const typed = text.length > 20 ? `${text.slice(0, 20)}…` : text;
    return { ok: false, error: t('refuse.value.notNumber', { range: rangeText(spec), text: `'${typed}'` }) };
  }
  const error = valueError(spec, value);
  return error === null ? { ok: true, value } : { ok: false, error };
}

/**
 * Why the scheme cannot be used, or null. Parameters with a fixed range are checked first (whole numbers
 * before real ones), so that no huge mask is ever built and a bound that depends on another parameter (GPP h
 * above m − 2 + log2(1 + 2^(l−1))) is never blamed for that parameter's value; then the mask gives its own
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
    if (error instanceof RangeError) return clause(coreErrorText(error.message));
    throw error;
  }
  return check((spec) => spec.above !== undefined);
}

const clamp = (x: number, min: number, max: number): number => Math.min(max, Math.max(min, x));

/** The entry's scheme from the current one: the same mask under the entry's name where there is one, else its start. */
function convert(current: Scheme, choice: string): Scheme | undefined {
  const target = choiceById(choice);
  if (target === undefined) return undefined;
  const family = familyOf(current);
  for (const twin of family.twins(current)) {
    const scheme = twin.scheme as Scheme;
    if (choiceOf(scheme) === choice && schemeError(scheme) === null) return scheme;
  }
  return target.start(family.traits(current), current, () => makeMask(current));
}

/**
 * The scheme the selector switches to, keeping what it can: Pitolli M = 2 with 0 < h_P < 2 and GPP (m, h)
 * are the same mask with h_GPP = m − log2(h_P); otherwise degree and dilation carry over where valid.
 */
export function schemeForChoice(current: Scheme, choice: string): Scheme {
  if (choiceOf(current) === choice) return current;
  const target = choiceById(choice);
  if (target === undefined) return current;
  const next = convert(current, choice)!;
  if (schemeError(next) === null) return next;
  // A real parameter out of range (GPP h below its new bound) is brought to the nearest end of its range.
  let clamped: Scheme = next;
  for (const spec of paramSpecs(next)) {
    const value = paramValue(next, spec.name);
    if (!spec.integer && value !== undefined) clamped = { ...clamped, [spec.name]: clamp(value, spec.min, spec.max) } as Scheme;
  }
  if (schemeError(clamped) === null) return clamped;
  return target.fallback;
}

/** The scheme's parameters in display order, as [name, value] pairs (the order the link writes them in). */
export function schemeParameters(scheme: Scheme): [ParamName, number][] {
  return familyOf(scheme).fields.flatMap((field) => {
    const value = (scheme as unknown as Record<string, unknown>)[field.name];
    return field.kind === 'number' && typeof value === 'number' ? [[field.name, value] as [ParamName, number]] : [];
  });
}
