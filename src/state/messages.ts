import type * as v from 'valibot';
import { t } from '../i18n/catalog';

/** A message as a clause inside a sentence of ours: without the full stop the core puts at its end. */
export function clause(text: string): string {
  return text.trim().replace(/\.+$/, '');
}

/** A message as a sentence of its own: a capital first letter, exactly one full stop at its end. */
export function sentence(text: string): string {
  const body = clause(text);
  return `${body.charAt(0).toUpperCase()}${body.slice(1)}.`;
}

/** A value as a message quotes it: short, in single quotes. */
export function quoted(text: string, max = 24): string {
  return `'${text.length > max ? `${text.slice(0, max)}…` : text}'`;
}

/** valibot's "expected" text ('"a" | "b"', 'number', 'Object') in our words. */
function expectedWords(expected: string | null): string {
  if (expected === null) return t('valid.somethingElse');
  const options = expected.split(' | ').map((option) => option.replace(/^"(.*)"$/, "'$1'"));
  const words = options.map((option) => {
    if (option === 'number') return t('valid.number');
    if (option === 'string') return t('valid.text');
    if (option === 'boolean') return t('valid.boolean');
    if (option === 'Array') return t('valid.list');
    if (option === 'Object') return t('valid.object');
    return option;
  });
  return words.length === 1 ? words[0]! : t('valid.or', { items: words.slice(0, -1).join(', '), last: words[words.length - 1]! });
}

/**
 * The message of an issue that its schema gives no words for: "must be a number, got 'x'", never valibot's
 * own "Invalid type: Expected …". issueText puts the field in front.
 */
export function fallbackMessage(issue: v.BaseIssue<unknown>): string {
  if (issue.expected === 'never') return t('valid.notAllowed', { key: quoted(String(issue.input)) });
  if (issue.input === undefined) return t('valid.missing');
  const received = typeof issue.input === 'string' ? quoted(issue.input) : issue.received;
  return t('valid.mustBe', { expected: expectedWords(issue.expected), received });
}

/** The valibot config every door parses with: stop at the first issue, in our words. */
export const PARSE_CONFIG = { abortEarly: true, message: fallbackMessage } as const;

/**
 * "points[3]: |x| must be at most 1e6": the first issue, prefixed by where it is, and the field named once
 * ("scheme.N must be a number", not "scheme.N: N must be a number").
 */
export function issueText(issues: readonly v.BaseIssue<unknown>[]): string {
  const issue = issues[0];
  if (issue === undefined) return t('valid.invalid');
  const path = issue.path ?? [];
  const where = path
    .map((item) => (typeof item.key === 'number' ? `[${item.key}]` : `.${String(item.key)}`))
    .join('')
    .replace(/^\./, '');
  const message = clause(issue.message);
  if (/^(must|is) /.test(message)) return `${where === '' ? t('valid.theValue') : where} ${message}`;
  if (where === '') return message;
  const last = path[path.length - 1]?.key;
  if (typeof last === 'string' && message.startsWith(`${last} `)) return `${where}${message.slice(last.length)}`;
  return `${where}: ${message}`;
}
