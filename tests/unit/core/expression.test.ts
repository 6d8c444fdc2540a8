import { describe, expect, it } from 'vitest';
import { checkExpression, compileExpression, ExpressionError, parseExpression } from '../../../src/core/expression/index';
import { MAX_EXPRESSION_LENGTH, MAX_NESTING } from '../../../src/core/budgets';

const at = (text: string, x = 0) => compileExpression(text)(x);

describe('compileExpression(text) evaluates', () => {
  it.each([
    ['1 + 2 * 3', 7],
    ['(1 + 2) * 3', 9],
    ['2^3^2', 512],
    ['-2^2', -4],
    ['2^-1', 0.5],
    ['1e-3 * 1000', 1],
    ['1.5E+2', 150],
    ['.5 + 5.', 5.5],
    ['10 / 4 / 5', 0.5],
    ['8 - 3 - 2', 3],
    ['--3', 3],
    ['+3', 3],
    ['2(3 + 4)', 14],
    ['(1 + 1)(2 + 1)', 6],
    ['3 < 4', 1],
    ['4 < 4', 0],
    ['4 <= 4', 1],
    ['5 > 4', 1],
    ['4 >= 5', 0],
    ['1 + 2 < 2 * 2', 1],
    ['min(3, 1, 2)', 1],
    ['max(3, 1, 2)', 3],
    ['pow(2, 10)', 1024],
    ['abs(-7)', 7],
    ['sign(-7)', -1],
    ['sign(0)', 0],
    ['floor(-1.5)', -2],
    ['ceil(-1.5)', -1],
    ['sqrt(16)', 4],
    ['exp(0)', 1],
    ['ln(1)', 0],
    ['log(1)', 0],
    ['step(-1)', 0],
    ['step(0)', 0.5],
    ['step(2)', 1],
    ['if(1, 2, 3)', 2],
    ['if(0, 2, 3)', 3],
    ['if(0, sqrt(-1), 3)', 3],
    ['atan(1) * 4 - pi', 0],
    ['asin(1) - acos(0)', 0],
    ['tan(0)', 0],
    ['\u22123 \u00d7 2', -6],
  ])('%s = %d', (text, value) => {
    expect(at(text)).toBeCloseTo(value, 14);
  });

  it('the constants pi and e are Math.PI and Math.E', () => {
    expect(at('pi')).toBe(Math.PI);
    expect(at('e')).toBe(Math.E);
  });

  it('x is the argument', () => {
    expect(compileExpression('x^2 - 1')(3)).toBe(8);
    expect(compileExpression('2x')(4)).toBe(8);
    expect(compileExpression('sin(x)')(Math.PI / 2)).toBe(1);
  });

  it('the paper\'s test function (10), written as in the paper, is 12.25 − x² inside [−3.5, 3.5] and 0 outside', () => {
    const f = compileExpression('if(abs(x) <= 3.5, (\u22123.5 \u2212 x)(\u22123.5 + x), 0)');
    for (const x of [-4, -3.5, -1, 0, 0.25, 2, 3.5, 5]) expect(f(x)).toBeCloseTo(Math.abs(x) <= 3.5 ? 12.25 - x * x : 0, 12);
  });

  it('log of a negative number is NaN, not an exception', () => {
    expect(at('log(-1)')).toBeNaN();
    expect(at('if(0/0, 1, 2)')).toBeNaN();
  });
});

describe('parseExpression(text) rejects bad input with the problem and its column', () => {
  it.each([
    ['sin(x))', "unexpected ')' at column 7"],
    ['foo(x)', "unknown function 'foo' at column 1"],
    ['y + 1', "unknown name 'y' at column 1"],
    ['(1 + 2', "missing ')' for the '(' at column 1"],
    ['sin(x', "missing ')' for the '(' at column 4"],
    ['1e', "expected a number after 'e' at column 3"],
    ['2e+', "expected a number after 'e' at column 4"],
    ['1 +', 'the expression ends too early: expected a number, x or a function at column 4'],
    ['', 'the expression ends too early: expected a number, x or a function at column 1'],
    ['1 # 2', "unexpected character '#' at column 3"],
    ['1..2', "unexpected '.' at column 3"],
    ['.', "expected a digit before or after '.' at column 1"],
    ['sin x', "expected '(' after the function 'sin' at column 5"],
    ['sin(1, 2)', "'sin' takes 1 argument, got 2 at column 1"],
    ['if(1, 2)', "'if' takes 3 arguments, got 2 at column 1"],
    ['max(1)', "'max' takes 2 to 16 arguments, got 1 at column 1"],
    ['1 < 2 < 3', "comparisons cannot be chained; use if() or parentheses before '<' at column 7"],
    ['(1, 2)', "expected ')' but found ',' at column 3"],
    ['* 2', "unexpected '*' at column 1"],
  ])('%j: %s', (text, message) => {
    let thrown: unknown = null;
    try {
      parseExpression(text);
    } catch (error) {
      thrown = error;
    }
    expect(thrown).toBeInstanceOf(RangeError);
    expect((thrown as Error).message).toBe(message);
  });

  it('the error is an ExpressionError (a RangeError) carrying the column', () => {
    try {
      parseExpression('1 + )');
      expect.unreachable();
    } catch (error) {
      expect(error).toBeInstanceOf(ExpressionError);
      expect(error).toBeInstanceOf(RangeError);
      expect((error as ExpressionError).column).toBe(5);
    }
  });

  it(`refuses text longer than ${MAX_EXPRESSION_LENGTH} characters`, () => {
    const long = 'x+'.repeat(MAX_EXPRESSION_LENGTH / 2) + 'x';
    expect(() => parseExpression(long)).toThrow(`the expression is longer than ${MAX_EXPRESSION_LENGTH} characters (${long.length})`);
    expect(() => parseExpression('x+'.repeat(MAX_EXPRESSION_LENGTH / 2 - 1) + 'x')).not.toThrow();
  });

  it(`refuses nesting deeper than ${MAX_NESTING} levels, without overflowing the stack`, () => {
    expect(() => parseExpression('('.repeat(MAX_NESTING) + 'x' + ')'.repeat(MAX_NESTING))).not.toThrow();
    expect(() => parseExpression('('.repeat(MAX_NESTING + 1) + 'x' + ')'.repeat(MAX_NESTING + 1))).toThrow(
      `the expression nests deeper than ${MAX_NESTING} levels at column ${MAX_NESTING + 1}`,
    );
    expect(() => parseExpression('-'.repeat(300) + 'x')).toThrow(/nests deeper/);
    expect(() => parseExpression('2^'.repeat(200) + '2')).toThrow(/nests deeper/);
  });
});

describe('checkExpression(text)', () => {
  it('gives f for a good expression and the message for a bad one', () => {
    const good = checkExpression('abs(x)');
    expect(good.ok && good.f(-2)).toBe(2);
    expect(checkExpression('foo(x)')).toEqual({ ok: false, error: "unknown function 'foo' at column 1" });
    expect(checkExpression('   ')).toEqual({ ok: false, error: 'enter an expression in x, for example abs(x)' });
  });
});
