import { t } from './catalog';

// JSON.parse refuses in the script engine's English, whatever the page's language: the page says where the text
// breaks off in its own words instead, and leaves the engine's sentence out.

/** Where `text` stops being JSON, from the engine's refusal, in the active locale; '' when the refusal says nothing. */
export function jsonErrorDetail(error: unknown, text: string): string {
  const message = error instanceof Error ? error.message : String(error);
  const at = /\bat position (\d+)/.exec(message);
  if (at !== null) {
    const before = text.slice(0, Number(at[1])).split('\n');
    return t('refuse.json.at', { line: String(before.length), column: String(before.at(-1)!.length + 1) });
  }
  // Firefox: "JSON.parse: unexpected character at line 1 column 2 of the JSON data".
  const lineColumn = /\bat line (\d+) column (\d+)/.exec(message);
  if (lineColumn !== null) return t('refuse.json.at', { line: lineColumn[1]!, column: lineColumn[2]! });
  if (/^Unexpected end of JSON input/.test(message)) return t('refuse.json.ends');
  const token = /^Unexpected token '(.{1,4})'/u.exec(message);
  return token === null ? '' : t('refuse.json.token', { token: token[1]! });
}
