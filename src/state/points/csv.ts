import { MAX_COORDINATE, MAX_POINTS } from '../../core/budgets';
import { parseNumberText } from '../numberText';
import type { Failure } from '../result';
import { t } from '../../i18n/catalog';
import type { Point } from '../types';

/** Points read from text, or why they could not be (naming the line). */
export type PointsResult = { readonly ok: true; readonly points: readonly Point[] } | Failure;

const notAPair = (): string => t('errors.csv.notAPair');

/**
 * The fields of one line. A tab separates first, as a spreadsheet copies cells; then a comma, a semicolon or
 * spaces. With a tab or a semicolon between the two numbers a comma inside one is a decimal comma ("0,5").
 */
function fields(line: string): { readonly values: string[]; readonly decimalComma: boolean } {
  const trimmed = line.trim();
  const split = (separator: string | RegExp) => trimmed.split(separator).map((field) => field.trim());
  const values = trimmed.includes('\t') ? split('\t') : trimmed.includes(';') ? split(';') : trimmed.includes(',') ? split(',') : split(/\s+/);
  // A spreadsheet row often ends with an empty cell.
  while (values.length > 2 && values[values.length - 1] === '') values.pop();
  return { values, decimalComma: trimmed.includes('\t') || trimmed.includes(';') };
}

function coordinate(field: string, decimalComma: boolean): number | undefined {
  const text = decimalComma && !field.includes('.') ? field.replace(/^([^,]*),([^,]*)$/, '$1.$2') : field;
  return parseNumberText(text);
}

function quote(text: string): string {
  return `'${text.length > 40 ? `${text.slice(0, 40)}…` : text}'`;
}

function lineError(line: number, text: string): Failure {
  return { ok: false, error: t('errors.csv.line', { line: String(line), text }) };
}

/** A first line such as "x,y" or "X<Tab>Y" names the columns. */
const HEADER = /^\s*["']?x["']?\s*[,;\t ]\s*["']?y["']?\s*[,;\t]*\s*$/i;

/**
 * Control points from pasted text: one `x,y` (or tab-separated) pair per line, blank lines skipped, a first
 * line "x,y" read as a header. Any other line that is not two finite numbers of size at most 1e6 refuses
 * the whole text, with the line's number (counting from 1, blank lines included).
 */
export function parsePointsCsv(text: string): PointsResult {
  const lines = text.split(/\r\n|\n|\r/);
  const points: Point[] = [];
  let first = true;
  for (let i = 0; i < lines.length; i++) {
    const line = lines[i]!;
    if (line.trim() === '') continue;
    if (first && HEADER.test(line)) {
      first = false;
      continue;
    }
    first = false;
    const { values, decimalComma } = fields(line);
    if (values.length !== 2) return lineError(i + 1, t('errors.csv.values', { count: values.length, quoted: quote(line.trim()), hint: notAPair() }));
    const xy: number[] = [];
    for (const [k, field] of values.entries()) {
      const name = k === 0 ? 'x' : 'y';
      const value = coordinate(field, decimalComma);
      if (value === undefined) return lineError(i + 1, t('errors.csv.notANumber', { name, quoted: quote(field), hint: notAPair() }));
      if (!Number.isFinite(value)) return lineError(i + 1, t('errors.csv.notFinite', { name, field }));
      if (Math.abs(value) > MAX_COORDINATE) return lineError(i + 1, t('errors.csv.tooLarge', { name, field }));
      xy.push(value + 0);
    }
    if (points.length === MAX_POINTS) return lineError(i + 1, t('errors.csv.tooMany', { max: String(MAX_POINTS) }));
    points.push([xy[0]!, xy[1]!]);
  }
  if (points.length === 0) return { ok: false, error: t('errors.csv.none', { hint: notAPair() }) };
  return { ok: true, points };
}

/** The points as text that parsePointsCsv reads back: one "x,y" line each. */
export function formatPointsCsv(points: readonly Point[]): string {
  return points.map(([x, y]) => `${String(x + 0)},${String(y + 0)}`).join('\n');
}
