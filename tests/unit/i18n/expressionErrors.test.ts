import { afterEach, describe, expect, it } from 'vitest';
import { checkExpression } from '../../../src/core/index';
import { coreErrorText } from '../../../src/i18n/coreErrors';
import { expressionErrorText } from '../../../src/i18n/expressionErrors';
import { activateLocale } from '../../../src/i18n/locales';

afterEach(() => activateLocale('en'));

/** The parser's own English refusal of `text`. */
function refusal(text: string): string {
  const check = checkExpression(text);
  if (check.ok) throw new Error(`${text} was read`);
  return check.error;
}

// One expression for each way the parser refuses one.
const BAD = ['', '('.repeat(45) + 'x' + ')'.repeat(45), '1 < 2 < 3', '1 +', ')', 'foo(x)', 'foo', 'sin x', 'sin(1, 2)', 'min(1)', '(1', '(1 2', 'x'.repeat(501), '1 $ 2', '.', '1.2.3', '1e'];

describe("the expression parser's refusals on the page", () => {
  it('are each known, and stay word for word in English', async () => {
    await activateLocale('en');
    for (const text of BAD) {
      expect(expressionErrorText(refusal(text)), text).toBe(refusal(text));
      expect(coreErrorText(refusal(text))).toBe(refusal(text));
    }
  });

  it('are said in Italian, with the column where the parser stopped', async () => {
    await activateLocale('it');
    expect(coreErrorText(refusal(''))).toBe('scrivi un’espressione in x, per esempio abs(x)');
    expect(coreErrorText(refusal('foo(x)'))).toBe('funzione sconosciuta ‘foo’ alla colonna 1');
    expect(coreErrorText(refusal('sin(1, 2)'))).toBe('‘sin’ vuole 1 argomento, ne ha 2 alla colonna 1');
    expect(coreErrorText(refusal('min(1)'))).toBe('‘min’ vuole da 2 a 16 argomenti, ne ha 1 alla colonna 1');
    expect(coreErrorText(refusal('(1'))).toBe('manca la ‘)’ della ‘(’ alla colonna 1');
    expect(coreErrorText(refusal('1 $ 2'))).toBe('carattere inatteso ‘$’ alla colonna 3');
  });

  it('leave every other text alone', () => {
    expect(expressionErrorText('the mask is too long')).toBeNull();
    expect(expressionErrorText('something at column 3')).toBeNull();
  });

  it('in Spanish and French too: no English word of the parser is left', async () => {
    for (const tag of ['es', 'fr'] as const) {
      await activateLocale(tag);
      for (const text of BAD) expect(coreErrorText(refusal(text)), `${tag}: ${text}`).not.toMatch(/\b(the|expected|unexpected|unknown|takes|column|missing|enter)\b/);
    }
  });
});
