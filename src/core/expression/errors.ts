/** Longest expression text the parser reads: a formula, not a program. */
export const MAX_EXPRESSION_LENGTH = 500;

/** Deepest nesting of parentheses, calls and unary operators the parser follows. */
export const MAX_NESTING = 40;

/** A bad expression: a RangeError whose message names the problem and, where there is one, its 1-based column. */
export class ExpressionError extends RangeError {
  readonly column: number | null;

  constructor(message: string, column: number | null) {
    super(column === null ? message : `${message} at column ${column}`);
    this.name = 'ExpressionError';
    this.column = column;
  }
}
