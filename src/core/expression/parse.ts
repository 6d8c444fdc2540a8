import { isConstant, type BinaryOperator, type Expr } from './ast';
import { ExpressionError } from './errors';
import { BUILT_INS, IF } from './functions';
import { tokenize, type Token } from './tokens';
import { MAX_NESTING } from '../budgets';

const COMPARISONS = new Set(['<', '<=', '>', '>=']);

/**
 * The syntax tree of an expression in x, by recursive descent over the grammar
 *   comparison := sum [(< | <= | > | >=) sum]
 *   sum        := product {(+ | −) product}
 *   product    := unary {(* | / | juxtaposition) unary}
 *   unary      := − unary | + unary | power
 *   power      := primary [^ unary]            (right-associative, and −2^2 = −4)
 *   primary    := number | x | pi | e | name(args) | (comparison)
 * Throws ExpressionError with the column of the first problem.
 */
export function parseExpression(text: string): Expr {
  const tokens = tokenize(text);
  let position = 0;
  let depth = 0;
  const peek = (): Token => tokens[position]!;
  const next = (): Token => tokens[position++]!;

  const nested = <T>(column: number, parse: () => T): T => {
    if (++depth > MAX_NESTING) throw new ExpressionError(`the expression nests deeper than ${MAX_NESTING} levels`, column);
    const result = parse();
    depth--;
    return result;
  };

  function comparison(): Expr {
    const left = sum();
    const token = peek();
    if (token.kind === 'operator' && COMPARISONS.has(token.text)) {
      next();
      const right = sum();
      const after = peek();
      if (after.kind === 'operator' && COMPARISONS.has(after.text)) {
        throw new ExpressionError(`comparisons cannot be chained; use if() or parentheses before '${after.text}'`, after.column);
      }
      return binary(token.text as BinaryOperator, left, right);
    }
    return left;
  }

  function sum(): Expr {
    let left = product();
    for (let token = peek(); token.kind === 'operator' && (token.text === '+' || token.text === '-'); token = peek()) {
      next();
      left = binary(token.text, left, product());
    }
    return left;
  }

  function product(): Expr {
    let left = unary();
    for (;;) {
      const token = peek();
      if (token.kind === 'operator' && (token.text === '*' || token.text === '/')) {
        next();
        left = binary(token.text, left, unary());
      } else if (token.kind === 'number' || token.kind === 'name' || token.kind === '(') {
        // Juxtaposition multiplies, so that the paper's (−3.5 − x)(−3.5 + x) and 2x read as written.
        left = binary('*', left, unary());
      } else {
        return left;
      }
    }
  }

  function unary(): Expr {
    const token = peek();
    if (token.kind === 'operator' && (token.text === '-' || token.text === '+')) {
      next();
      const operand = nested(token.column, unary);
      return token.text === '-' ? { kind: 'negate', operand } : operand;
    }
    return power();
  }

  function power(): Expr {
    const base = primary();
    const token = peek();
    if (token.kind === 'operator' && token.text === '^') {
      next();
      return binary('^', base, nested(token.column, unary));
    }
    return base;
  }

  function primary(): Expr {
    const token = next();
    switch (token.kind) {
      case 'number':
        return { kind: 'number', value: token.value! };
      case 'name':
        return name(token);
      case '(': {
        const inner = nested(token.column, comparison);
        expectClose(token);
        return inner;
      }
      case 'end':
        throw new ExpressionError('the expression ends too early: expected a number, x or a function', token.column);
      default:
        throw new ExpressionError(`unexpected '${token.text}'`, token.column);
    }
  }

  function name(token: Token): Expr {
    const text = token.text;
    if (text === 'x') return { kind: 'variable' };
    if (isConstant(text)) return { kind: 'constant', name: text };
    const builtIn = BUILT_INS.get(text);
    if (!builtIn && text !== IF) throw new ExpressionError(`unknown ${peek().kind === '(' ? 'function' : 'name'} '${text}'`, token.column);
    const open = next();
    if (open.kind !== '(') throw new ExpressionError(`expected '(' after the function '${text}'`, open.column);
    const args = nested(open.column, () => argumentList(open));
    const [min, max] = builtIn ? [builtIn.minArgs, builtIn.maxArgs] : [3, 3];
    if (args.length < min || args.length > max) {
      const wanted = min === max ? `${min}` : `${min} to ${max}`;
      throw new ExpressionError(`'${text}' takes ${wanted} argument${max === 1 ? '' : 's'}, got ${args.length}`, token.column);
    }
    return { kind: 'call', name: text, args };
  }

  function argumentList(open: Token): Expr[] {
    const args = [comparison()];
    while (peek().kind === ',') {
      next();
      args.push(comparison());
    }
    expectClose(open);
    return args;
  }

  function expectClose(open: Token): void {
    const token = next();
    if (token.kind === ')') return;
    if (token.kind === 'end') throw new ExpressionError(`missing ')' for the '(' at column ${open.column}`, null);
    throw new ExpressionError(`expected ')' but found '${token.text}'`, token.column);
  }

  const tree = comparison();
  const rest = peek();
  if (rest.kind !== 'end') throw new ExpressionError(`unexpected '${rest.text}'`, rest.column);
  return tree;
}

function binary(operator: string, left: Expr, right: Expr): Expr {
  return { kind: 'binary', operator: operator as BinaryOperator, left, right };
}

