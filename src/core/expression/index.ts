import { compile, type RealFunction } from './compile';
import { parseExpression } from './parse';
import type { Result } from '../result';

export type { Expr, BinaryOperator, ConstantName } from './ast';
export type { RealFunction } from './compile';
export { ExpressionError } from './errors';
export { BUILT_INS, heaviside } from './functions';
export { parseExpression } from './parse';
export { compile } from './compile';
export { printExpression } from './print';
export { tokenize } from './tokens';

/** f(x) from the text of an expression in x; throws ExpressionError naming the problem and its column. */
export function compileExpression(text: string): RealFunction {
  return compile(parseExpression(text));
}

/** The outcome of reading an expression: f, or the parser's message, for live validation. */
export type ExpressionCheck = Result<{ readonly f: RealFunction }>;

/** Reads an expression without throwing: f, or the message of the first problem (an empty text is one). */
export function checkExpression(text: string): ExpressionCheck {
  if (text.trim() === '') return { ok: false, error: 'enter an expression in x, for example abs(x)' };
  try {
    return { ok: true, f: compileExpression(text) };
  } catch (error) {
    if (error instanceof RangeError) return { ok: false, error: error.message };
    throw error;
  }
}
