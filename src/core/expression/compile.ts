import { CONSTANTS, type BinaryOperator, type Expr } from './ast';
import { BUILT_INS, IF } from './functions';

/** A compiled expression: f(x). */
export type RealFunction = (x: number) => number;

const BINARY: Readonly<Record<BinaryOperator, (a: number, b: number) => number>> = {
  '+': (a, b) => a + b,
  '-': (a, b) => a - b,
  '*': (a, b) => a * b,
  '/': (a, b) => a / b,
  '^': (a, b) => a ** b,
  '<': (a, b) => (a < b ? 1 : 0),
  '<=': (a, b) => (a <= b ? 1 : 0),
  '>': (a, b) => (a > b ? 1 : 0),
  '>=': (a, b) => (a >= b ? 1 : 0),
};

/**
 * The tree as a closure x ↦ value, built from closures over its subtrees (no eval, no new Function).
 * Comparisons give 1 or 0; if(c, a, b) evaluates only the branch it takes, and gives NaN for a NaN condition.
 */
export function compile(tree: Expr): RealFunction {
  switch (tree.kind) {
    case 'number': {
      const value = tree.value;
      return () => value;
    }
    case 'variable':
      return (x) => x;
    case 'constant': {
      const value = CONSTANTS[tree.name];
      return () => value;
    }
    case 'negate': {
      const operand = compile(tree.operand);
      return (x) => -operand(x);
    }
    case 'binary': {
      const apply = BINARY[tree.operator];
      const left = compile(tree.left);
      const right = compile(tree.right);
      return (x) => apply(left(x), right(x));
    }
    case 'call': {
      const args = tree.args.map(compile);
      if (tree.name === IF) {
        const [condition, then, otherwise] = args as [RealFunction, RealFunction, RealFunction];
        return (x) => {
          const c = condition(x);
          return Number.isNaN(c) ? NaN : c !== 0 ? then(x) : otherwise(x);
        };
      }
      const builtIn = BUILT_INS.get(tree.name);
      if (!builtIn) throw new RangeError(`unknown function '${tree.name}'`);
      return (x) => builtIn.apply(args.map((arg) => arg(x)));
    }
  }
}
