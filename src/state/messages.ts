import type * as v from 'valibot';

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
  if (expected === null) return 'something else';
  const options = expected.split(' | ').map((option) => option.replace(/^"(.*)"$/, "'$1'"));
  const words = options.map((option) => {
    if (option === 'number') return 'a number';
    if (option === 'string') return 'text';
    if (option === 'boolean') return 'true or false';
    if (option === 'Array') return 'a list';
    if (option === 'Object') return 'an object';
    return option;
  });
  return words.length === 1 ? words[0]! : `${words.slice(0, -1).join(', ')} or ${words[words.length - 1]}`;
}

/**
 * The message of an issue that its schema gives no words for: "must be a number, got 'x'", never valibot's
 * own "Invalid type: Expected …". issueText puts the field in front.
 */
export function fallbackMessage(issue: v.BaseIssue<unknown>): string {
  if (issue.expected === 'never') return `is not allowed here (unknown key ${quoted(String(issue.input))})`;
  if (issue.input === undefined) return 'is missing';
  const received = typeof issue.input === 'string' ? quoted(issue.input) : issue.received;
  return `must be ${expectedWords(issue.expected)}, got ${received}`;
}

/** The valibot config every door parses with: stop at the first issue, in our words. */
export const PARSE_CONFIG = { abortEarly: true, message: fallbackMessage } as const;

/**
 * "points[3]: |x| must be at most 1e6": the first issue, prefixed by where it is, and the field named once
 * ("scheme.N must be a number", not "scheme.N: N must be a number").
 */
export function issueText(issues: readonly v.BaseIssue<unknown>[]): string {
  const issue = issues[0];
  if (issue === undefined) return 'invalid value';
  const path = issue.path ?? [];
  const where = path
    .map((item) => (typeof item.key === 'number' ? `[${item.key}]` : `.${String(item.key)}`))
    .join('')
    .replace(/^\./, '');
  const message = clause(issue.message);
  if (/^(must|is) /.test(message)) return `${where === '' ? 'the value' : where} ${message}`;
  if (where === '') return message;
  const last = path[path.length - 1]?.key;
  if (typeof last === 'string' && message.startsWith(`${last} `)) return `${where}${message.slice(last.length)}`;
  return `${where}: ${message}`;
}
