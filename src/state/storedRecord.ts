import * as v from 'valibot';
import { validateDesign } from './design';
import { issueText, PARSE_CONFIG } from './messages';
import type { Result } from './result';
import { parseUntrustedJson } from './safeJson';
import type { Design } from './types';
import { t } from '../i18n/catalog';
import { MAX_RECORD_STORED_LENGTH } from '../core/budgets';

/*
 * A design kept in browser storage by the autosave: {format: 'ripplet/1', design, tab, at, closed}. tab is the
 * id of the tab that wrote it, at the time (ms since 1970) of the edit that made the design, closed whether that
 * tab has gone. Records written before tabs existed hold only format and design; they read as tab '' at 0.
 */

export const RECORD_FORMAT = 'ripplet/1';

export interface StoredRecord {
  readonly design: Design;
  readonly tab: string;
  readonly at: number;
  readonly closed: boolean;
}

const recordSchema = v.object({
  format: v.literal(RECORD_FORMAT, () => t('errors.schema.format', { format: RECORD_FORMAT })),
  design: v.unknown(),
  tab: v.optional(v.pipe(v.string(() => t('errors.schema.text', { name: 'tab' })), v.maxLength(64, () => t('errors.schema.textMax', { name: 'tab', max: '64' }))), ''),
  at: v.optional(v.pipe(v.number(() => t('errors.schema.number', { name: 'at' })), v.finite(() => t('valid.isFinite', { name: 'at' })), v.minValue(0, () => t('errors.schema.atLeast', { name: 'at', min: '0' }))), 0),
  closed: v.optional(v.boolean(() => t('errors.schema.boolean', { name: 'closed' })), false),
});

/** Reads a stored record's text: the record, or why it is damaged (`what` names it: "the autosave"). */
export function readRecord(text: string, what: string): Result<{ readonly record: StoredRecord }> {
  const parsed = parseUntrustedJson(text, MAX_RECORD_STORED_LENGTH, what);
  if (!parsed.ok) return parsed;
  const record = v.safeParse(recordSchema, parsed.value, PARSE_CONFIG);
  if (!record.success) return { ok: false, error: t('storage.damaged', { what, error: issueText(record.issues) }) };
  const design = validateDesign(record.output.design);
  if (!design.ok) return { ok: false, error: t('storage.damagedDesign', { what, error: design.error }) };
  const { tab, at, closed } = record.output;
  return { ok: true, record: { design: design.design, tab, at, closed } };
}

/** The text stored for a record. */
export function recordText(record: StoredRecord): string {
  return JSON.stringify({ format: RECORD_FORMAT, design: record.design, tab: record.tab, at: record.at, closed: record.closed });
}
