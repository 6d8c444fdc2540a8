

/** A bad expression: a RangeError whose message names the problem and, where there is one, its 1-based column. */
export class ExpressionError extends RangeError {
  readonly column: number | null;

  constructor(message: string, column: number | null) {
    super(column === null ? message : `${message} at column ${column}`);
    this.name = 'ExpressionError';
    this.column = column;
  }
}
