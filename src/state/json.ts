import * as v from 'valibot';
import { MAX_VALUES } from '../core/index';
import { validateDesign } from './design';
import type { DesignResult } from './result';
import { parseUntrustedJson } from './safeJson';
import { issueText, PARSE_CONFIG } from './messages';
import { endsSchema, levelSchema, pointsSchema, schemeSchema } from './schemas';
import type { Design } from './types';
import { MAX_JSON_LENGTH } from '../core/budgets';
import { say, t, type NamedMessage } from '../i18n/catalog';

/*
 * The file format "ripplet/1": the design (scheme, closed, ends, controlPoints, level) and, as outputs
 * for other programs, what was computed from it (mask, dilation, curveLevel, curve, phi). Side by side, compare
 * holds the second scheme and its own outputs: { scheme, mask, dilation, curveLevel, curve, phi }.
 * Import reads only the design; the outputs are checked for shape so that a damaged file is noticed.
 */

export const FORMAT = 'ripplet/1';

/** What the worker computed for the design, written alongside it. */
export interface ComputedOutputs {
  readonly mask: Float64Array;
  readonly dilation: number;
  readonly curve: Float64Array;
  readonly phi: { readonly x: Float64Array; readonly y: Float64Array };
  readonly level: number;
  /** Why interpolated ends fell back to free ends, when they did. */
  readonly endsFallback?: string;
  /** The same, as a message said in the page's language. */
  readonly endsFallbackMessage?: NamedMessage;
}

const number = (x: number): string => (Number.isFinite(x) ? JSON.stringify(x) : 'null');

function numberBlock(values: ArrayLike<number>, indent: string): string {
  const lines: string[] = [];
  for (let i = 0; i < values.length; i += 8) {
    lines.push(indent + Array.from({ length: Math.min(8, values.length - i) }, (_, j) => number(values[i + j]!)).join(', '));
  }
  return lines.length === 0 ? '[]' : `[\n${lines.join(',\n')}\n${indent.slice(2)}]`;
}

function pairBlock(values: ArrayLike<number>, indent: string): string {
  const lines: string[] = [];
  for (let i = 0; i + 1 < values.length; i += 2) lines.push(`${indent}[${number(values[i]!)}, ${number(values[i + 1]!)}]`);
  return lines.length === 0 ? '[]' : `[\n${lines.join(',\n')}\n${indent.slice(2)}]`;
}

const schemeText = (scheme: Design['scheme']): string => JSON.stringify(scheme).replace(/,"/g, ', "').replace(/":/g, '": ');

const objectText = (fields: readonly [string, string][], indent: string): string =>
  `{\n${fields.map(([key, value]) => `${indent}  "${key}": ${value}`).join(',\n')}\n${indent}}`;

/** The outputs of one scheme's frame as file fields, indented for their depth. */
function outputFields(computed: ComputedOutputs, indent: string): { readonly mask: [string, string][]; readonly curve: [string, string][] } {
  const inner = `${indent}    `;
  return {
    mask: [['mask', numberBlock(computed.mask, inner)], ['dilation', number(computed.dilation)]],
    curve: [
      ['curveLevel', number(computed.level)],
      ['curve', pairBlock(computed.curve, inner)],
      ['phi', `{\n${inner}"x": ${numberBlock(computed.phi.x, `${inner}  `)},\n${inner}"y": ${numberBlock(computed.phi.y, `${inner}  `)}\n${indent}  }`],
    ],
  };
}

/**
 * The design and its computed outputs as a pretty-printed "ripplet/1" file; numbers keep full precision. The
 * file says what was drawn: when interpolated ends fell back to free ends, "ends" is "free" and "note" says why.
 * Side by side, `compare` holds the second scheme and, when its frame is given, the same outputs computed for it.
 */
export function exportJson(design: Design, computed: ComputedOutputs, compared: ComputedOutputs | null = null): string {
  const outputs = outputFields(computed, '');
  const fellBack = design.ends === 'interpolate' && !design.closed && computed.endsFallback !== undefined;
  const note = fellBack ? [['note', JSON.stringify(t('errors.json.endsNote', { why: computed.endsFallbackMessage === undefined ? computed.endsFallback ?? '' : say(computed.endsFallbackMessage) }))] as [string, string]] : [];
  const fields: [string, string][] = [
    ['format', JSON.stringify(FORMAT)],
    ['scheme', schemeText(design.scheme)],
    ...outputs.mask,
    ['closed', String(design.closed)],
    ['ends', JSON.stringify(fellBack ? 'free' : design.ends)],
    ...note,
    ['controlPoints', pairBlock(design.points.flat(), '    ')],
    ['level', design.level === 'auto' ? '"auto"' : number(design.level)],
    ...outputs.curve,
  ];
  if (design.compare !== undefined) {
    const side = compared === null ? null : outputFields(compared, '  ');
    fields.push(['compare', objectText([['scheme', schemeText(design.compare)], ...(side === null ? [] : [...side.mask, ...side.curve])], '  ')]);
  }
  return `${objectText(fields, '')}\n`;
}

const output = (name: string) => v.nullable(v.pipe(v.number(`${name} must hold numbers`), v.finite(`${name} must hold finite numbers`)));

const numberList = (name: string) =>
  v.pipe(
    v.custom<unknown[]>(Array.isArray, () => t('errors.schema.numberList', { name })),
    v.maxLength(MAX_VALUES, (issue) => t('errors.schema.tooManyEntries', { name, count: issue.received })),
    v.array(output(name)),
  );

const pairList = (name: string) =>
  v.pipe(
    v.custom<unknown[]>(Array.isArray, () => t('errors.schema.pointList', { name })),
    v.maxLength(MAX_VALUES, (issue) => t('errors.schema.tooManyEntries', { name, count: issue.received })),
    v.array(v.pipe(v.custom<unknown[]>(Array.isArray, () => t('errors.schema.pointList', { name })), v.length(2, () => t('errors.schema.pointCoords', { name })), v.array(output(name)))),
  );

const keyMessage = (what: () => string) => (issue: v.BaseIssue<unknown>): string => {
  const key = issue.path?.[issue.path.length - 1]?.key;
  if (issue.expected === 'never') return t('errors.schema.unknownKey', { key: String(issue.input), what: what() });
  if (key !== undefined && issue.input === undefined) return t('errors.schema.missing', { key: String(key) });
  return t('errors.schema.object', { what: what() });
};

/** What was computed from a scheme, written for other programs; checked for shape only. */
const outputEntries = {
  mask: v.optional(numberList('mask')),
  dilation: v.optional(v.pipe(v.number(() => t('errors.schema.number', { name: 'dilation' })), v.integer(() => t('errors.schema.whole', { name: 'dilation' })), v.minValue(2, () => t('errors.schema.atLeast', { name: 'dilation', min: '2' })))),
  curveLevel: v.optional(v.pipe(v.number(() => t('errors.schema.number', { name: 'curveLevel' })), v.integer(() => t('errors.schema.whole', { name: 'curveLevel' })), v.minValue(0, () => t('errors.schema.atLeast', { name: 'curveLevel', min: '0' })))),
  curve: v.optional(pairList('curve')),
  phi: v.optional(
    v.pipe(
      v.strictObject({ x: numberList('phi.x'), y: numberList('phi.y') }, keyMessage(() => 'phi')),
      v.check((phi) => phi.x.length === phi.y.length, () => t('errors.schema.sameLength')),
    ),
  ),
};

const fileSchema = v.strictObject(
  {
    format: v.literal(FORMAT),
    scheme: schemeSchema,
    closed: v.boolean(() => t('errors.schema.boolean', { name: 'closed' })),
    ends: endsSchema,
    note: v.optional(v.pipe(v.string(() => t('errors.schema.text', { name: 'note' })), v.maxLength(2000, () => t('errors.schema.textMax', { name: 'note', max: '2000' })))),
    controlPoints: pointsSchema('controlPoints'),
    level: levelSchema,
    ...outputEntries,
    compare: v.optional(v.strictObject({ scheme: schemeSchema, ...outputEntries }, keyMessage(() => 'compare'))),
  },
  keyMessage(() => t('errors.schema.theFile')),
);

/** Reads a "ripplet/1" file: the design it holds, or a specific message; nothing is changed unless it is valid. */
export function importJson(text: string): DesignResult {
  const parsed = parseUntrustedJson(text, MAX_JSON_LENGTH, t('errors.schema.theFile'));
  if (!parsed.ok) return parsed;
  const value = parsed.value;
  if (typeof value !== 'object' || value === null || Array.isArray(value)) return { ok: false, error: t('errors.json.notObject') };
  const format: unknown = (value as Record<string, unknown>).format;
  if (format === undefined) return { ok: false, error: t('errors.json.formatMissing', { format: FORMAT }) };
  if (format !== FORMAT) return { ok: false, error: t('errors.json.formatWrong', { format: FORMAT, got: String(format).slice(0, 40) }) };
  const file = v.safeParse(fileSchema, value, PARSE_CONFIG);
  if (!file.success) return { ok: false, error: issueText(file.issues) };
  const { scheme, closed, ends, controlPoints, level, compare } = file.output;
  const design = { scheme, points: controlPoints, closed, ends, level };
  return validateDesign(compare === undefined ? design : { ...design, compare: compare.scheme }, { points: 'controlPoints' });
}
