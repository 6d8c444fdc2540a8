import { MAX_JSON_DEPTH } from '../core/budgets';
import { t } from '../i18n/catalog';
import { jsonErrorDetail } from '../i18n/jsonErrors';

/** Keys that could reach an object's prototype if parsed data were ever merged into another object. */
const FORBIDDEN_KEYS = new Set(['__proto__', 'constructor', 'prototype']);

/** An array of plain values only, such as a point [x, y]: nothing in it can hide a key. */
function isFlat(value: object): boolean {
  if (!Array.isArray(value)) return false;
  for (const item of value) if (typeof item === 'object' && item !== null) return false;
  return true;
}

/**
 * JSON.parse for untrusted text: refuses text over maxLength before parsing, nesting deeper than 64,
 * and any object key __proto__, constructor or prototype, wherever it is.
 */
export function parseUntrustedJson(text: string, maxLength: number, what: string): { ok: true; value: unknown } | { ok: false; error: string } {
  if (text.length > maxLength) return { ok: false, error: t('refuse.json.tooLong', { what, length: String(text.length), max: String(maxLength) }) };
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (error) {
    const detail = jsonErrorDetail(error, text);
    return { ok: false, error: detail === '' ? t('refuse.json.notJson', { what }) : t('refuse.json.notJsonDetail', { what, detail }) };
  }
  const stack: [unknown, number, string][] = [[value, 0, '']];
  while (stack.length > 0) {
    const [node, depth, path] = stack.pop()!;
    if (typeof node !== 'object' || node === null) continue;
    if (depth > MAX_JSON_DEPTH) return { ok: false, error: t('refuse.json.tooDeep', { what, depth: String(MAX_JSON_DEPTH), path }) };
    if (Array.isArray(node)) {
      // Points and number lists are the bulk of a file and cannot hide keys: skip them without a visit.
      for (let i = 0; i < node.length; i++) {
        const item: unknown = node[i];
        if (typeof item !== 'object' || item === null || isFlat(item)) continue;
        stack.push([item, depth + 1, `${path}[${i}]`]);
      }
      continue;
    }
    for (const key of Object.keys(node)) {
      if (FORBIDDEN_KEYS.has(key)) return { ok: false, error: t('refuse.json.forbiddenKey', { what, key, path: path === '' ? t('refuse.json.topLevel') : path }) };
      stack.push([(node as Record<string, unknown>)[key], depth + 1, path === '' ? key : `${path}.${key}`]);
    }
  }
  return { ok: true, value };
}
