import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  compileExpression,
  parseExpression,
  printExpression,
  tokenize,
  type BinaryOperator,
  type Expr,
} from '../../../src/core/expression/index';

const OPERATORS: BinaryOperator[] = ['+', '-', '*', '/', '^', '<', '<=', '>', '>='];
const UNARY = ['sin', 'cos', 'tan', 'asin', 'acos', 'atan', 'exp', 'log', 'ln', 'sqrt', 'abs', 'sign', 'floor', 'ceil', 'step'];

/** An evaluator written apart from the compiler, straight from the functions' definitions. */
function reference(tree: Expr, x: number): number {
  const r = (t: Expr) => reference(t, x);
  switch (tree.kind) {
    case 'number':
      return tree.value;
    case 'variable':
      return x;
    case 'constant':
      return tree.name === 'pi' ? Math.PI : Math.E;
    case 'negate':
      return -r(tree.operand);
    case 'binary': {
      const a = r(tree.left);
      const b = r(tree.right);
      const table: Record<BinaryOperator, number> = {
        '+': a + b, '-': a - b, '*': a * b, '/': a / b, '^': Math.pow(a, b),
        '<': Number(a < b), '<=': Number(a <= b), '>': Number(a > b), '>=': Number(a >= b),
      };
      return table[tree.operator];
    }
    case 'call': {
      if (tree.name === 'if') {
        const c = r(tree.args[0]!);
        return Number.isNaN(c) ? NaN : c !== 0 ? r(tree.args[1]!) : r(tree.args[2]!);
      }
      const v = tree.args.map(r);
      const a = v[0]!;
      switch (tree.name) {
        case 'min': return Math.min(...v);
        case 'max': return Math.max(...v);
        case 'pow': return Math.pow(a, v[1]!);
        case 'sign': return a > 0 ? 1 : a < 0 ? -1 : a === 0 ? 0 : NaN;
        case 'step': return a > 0 ? 1 : a < 0 ? 0 : a === 0 ? 0.5 : NaN;
        case 'ln': return Math.log(a);
        default: return (Math as unknown as Record<string, (v: number) => number>)[tree.name]!(a);
      }
    }
  }
}

const leaf: fc.Arbitrary<Expr> = fc.oneof(
  fc.double({ min: 0, max: 1e6, noNaN: true }).map((v): Expr => ({ kind: 'number', value: Math.abs(v) })),
  fc.integer({ min: 0, max: 9 }).map((v): Expr => ({ kind: 'number', value: v })),
  fc.constant<Expr>({ kind: 'variable' }),
  fc.constantFrom<Expr>({ kind: 'constant', name: 'pi' }, { kind: 'constant', name: 'e' }),
);

const { tree } = fc.letrec<{ tree: Expr }>((tie) => ({
  tree: fc.oneof(
    { depthSize: 'small', withCrossShrink: true },
    leaf,
    tie('tree').map((operand): Expr => ({ kind: 'negate', operand })),
    fc.record({ operator: fc.constantFrom(...OPERATORS), left: tie('tree'), right: tie('tree') }).map((b): Expr => ({ kind: 'binary', ...b })),
    fc.record({ name: fc.constantFrom(...UNARY), arg: tie('tree') }).map(({ name, arg }): Expr => ({ kind: 'call', name, args: [arg] })),
    fc.record({ name: fc.constantFrom('min', 'max', 'pow'), args: fc.array(tie('tree'), { minLength: 2, maxLength: 2 }) })
      .map(({ name, args }): Expr => ({ kind: 'call', name, args })),
    fc.array(tie('tree'), { minLength: 3, maxLength: 3 }).map((args): Expr => ({ kind: 'call', name: 'if', args })),
  ),
}));

// Printed trees must stay under the length and nesting caps.
const smallTree = tree.filter((t) => printExpression(t).length <= 500 && depth(t) <= 12);

function depth(t: Expr): number {
  switch (t.kind) {
    case 'negate': return 1 + depth(t.operand);
    case 'binary': return 1 + Math.max(depth(t.left), depth(t.right));
    case 'call': return 1 + Math.max(...t.args.map(depth));
    default: return 0;
  }
}

const xs = fc.oneof(fc.double({ min: -10, max: 10, noNaN: true }), fc.constantFrom(0, 1, -1, 0.5));

describe('expression properties', () => {
  it('printing a random tree and parsing it back gives the same tree', () => {
    fc.assert(fc.property(smallTree, (t) => {
      expect(parseExpression(printExpression(t))).toEqual(t);
    }));
  });

  it('printing a random tree and compiling it gives the value of an independent evaluator, NaN included', () => {
    fc.assert(fc.property(smallTree, xs, (t, x) => {
      // Object.is: NaN equals NaN, and 0 differs from −0.
      expect(Object.is(compileExpression(printExpression(t))(x), reference(t, x))).toBe(true);
    }));
  });

  it('spaces between tokens do not change the value', () => {
    fc.assert(fc.property(smallTree, xs, fc.array(fc.constantFrom(' ', '  ', '\t'), { minLength: 1, maxLength: 5 }), (t, x, gaps) => {
      const text = printExpression(t);
      const spaced = tokenize(text).map((token, i) => token.text + gaps[i % gaps.length]!).join('');
      expect(compileExpression(spaced)(x)).toStrictEqual(compileExpression(text)(x));
    }));
  });

  it('any text either parses or throws a RangeError; nothing else escapes', () => {
    const pieces = fc.constantFrom('x', '1', '2.5', 'e', 'pi', '(', ')', ',', '+', '-', '*', '/', '^', '<', '<=', 'sin', 'if', 'max', 'foo', '1e', '.', ' ', '#');
    fc.assert(fc.property(fc.oneof(fc.string({ maxLength: 60 }), fc.array(pieces, { maxLength: 40 }).map((p) => p.join(''))), (text) => {
      try {
        parseExpression(text);
      } catch (error) {
        expect(error).toBeInstanceOf(RangeError);
      }
    }), { numRuns: 2000 });
  });
});
