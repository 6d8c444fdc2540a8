import { afterEach, describe, expect, it } from 'vitest';
import { jsonErrorDetail } from '../../../src/i18n/jsonErrors';
import { activateLocale } from '../../../src/i18n/locales';

afterEach(() => activateLocale('en'));

/** What the page says of `text` that JSON.parse refuses. */
function detail(text: string): string {
  try {
    JSON.parse(text);
  } catch (error) {
    return jsonErrorDetail(error, text);
  }
  throw new Error(`${text} was read`);
}

describe("JSON.parse's refusal on the page", () => {
  it('says where the text breaks off, counting lines and columns from 1', async () => {
    await activateLocale('en');
    expect(detail('{\n  "a": 1\n  "b": 2\n}')).toBe('it breaks off at line 3, column 3');
    expect(detail('[1, 2]x')).toBe('it breaks off at line 1, column 7');
    expect(detail('{"format": ')).toBe('it ends too early');
    expect(detail('not json')).toBe("unexpected 'o'");
  });

  it('leaves out an engine sentence it does not know, rather than show its English', () => {
    expect(jsonErrorDetail(new SyntaxError('JSON.parse: something else'), '')).toBe('');
    expect(jsonErrorDetail(new SyntaxError('JSON.parse: unexpected character at line 2 column 5 of the JSON data'), '')).toBe('it breaks off at line 2, column 5');
  });

  it('says it in Italian, with no word of the engine', async () => {
    await activateLocale('it');
    expect(detail('{\n  "a": 1\n  "b": 2\n}')).toBe('si interrompe alla riga 3, colonna 3');
    expect(detail('{"format": ')).toBe('finisce troppo presto');
  });
});
