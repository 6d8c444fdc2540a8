import { ExpressionError } from './errors';
import { MAX_EXPRESSION_LENGTH } from '../budgets';

export type TokenKind = 'number' | 'name' | 'operator' | '(' | ')' | ',' | 'end';

/** A token with its text and the 1-based column where it starts. */
export interface Token {
  readonly kind: TokenKind;
  readonly text: string;
  readonly column: number;
  /** The value of a number token. */
  readonly value?: number;
}

const TWO_CHARACTER = new Set(['<=', '>=']);
const ONE_CHARACTER = new Set(['+', '-', '*', '/', '^', '<', '>']);
// Typographic signs that people paste from papers: the minus sign, the multiplication sign and the dot.
const ALIASES: Readonly<Record<string, string>> = { '\u2212': '-', '\u00d7': '*', '\u00b7': '*' };

/** The tokens of an expression, ending with an 'end' token; throws ExpressionError at the first bad character. */
export function tokenize(text: string): Token[] {
  if (text.length > MAX_EXPRESSION_LENGTH) {
    throw new ExpressionError(`the expression is longer than ${MAX_EXPRESSION_LENGTH} characters (${text.length})`, null);
  }
  const tokens: Token[] = [];
  let i = 0;
  while (i < text.length) {
    const c = ALIASES[text[i]!] ?? text[i]!;
    const column = i + 1;
    if (/\s/.test(c)) {
      i++;
    } else if (/[0-9.]/.test(c)) {
      const end = scanNumber(text, i);
      const literal = text.slice(i, end);
      tokens.push({ kind: 'number', text: literal, column, value: Number(literal) });
      i = end;
    } else if (/[A-Za-z_]/.test(c)) {
      const match = /^[A-Za-z_][A-Za-z0-9_]*/.exec(text.slice(i))!;
      tokens.push({ kind: 'name', text: match[0], column });
      i += match[0].length;
    } else if (TWO_CHARACTER.has(text.slice(i, i + 2))) {
      tokens.push({ kind: 'operator', text: text.slice(i, i + 2), column });
      i += 2;
    } else if (ONE_CHARACTER.has(c)) {
      tokens.push({ kind: 'operator', text: c, column });
      i++;
    } else if (c === '(' || c === ')' || c === ',') {
      tokens.push({ kind: c, text: c, column });
      i++;
    } else {
      throw new ExpressionError(`unexpected character '${c}'`, column);
    }
  }
  tokens.push({ kind: 'end', text: '', column: text.length + 1 });
  return tokens;
}

/** The index just past the number literal that starts at `start`: digits, one '.', and an exponent e±digits. */
function scanNumber(text: string, start: number): number {
  let i = start;
  const digits = () => {
    const from = i;
    while (i < text.length && /[0-9]/.test(text[i]!)) i++;
    return i - from;
  };
  let count = digits();
  if (text[i] === '.') {
    i++;
    count += digits();
  }
  if (count === 0) throw new ExpressionError("expected a digit before or after '.'", start + 1);
  if (text[i] === '.') throw new ExpressionError("unexpected '.'", i + 1);
  if (text[i] === 'e' || text[i] === 'E') {
    const e = i;
    i++;
    if (text[i] === '+' || text[i] === '-') i++;
    if (digits() === 0) throw new ExpressionError(`expected a number after '${text[e]}'`, i + 1);
  }
  return i;
}
