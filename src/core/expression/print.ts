import type { Expr } from './ast';

/** The tree as text that parses back to the same tree: every operation in parentheses, numbers exact. */
export function printExpression(tree: Expr): string {
  switch (tree.kind) {
    case 'number':
      // String(v) is the shortest text that reads back as v; a negative literal needs the unary minus's parentheses.
      return tree.value < 0 || Object.is(tree.value, -0) ? `(-${String(-tree.value)})` : String(tree.value);
    case 'variable':
      return 'x';
    case 'constant':
      return tree.name;
    case 'negate':
      return `(-${printExpression(tree.operand)})`;
    case 'binary':
      return `(${printExpression(tree.left)} ${tree.operator} ${printExpression(tree.right)})`;
    case 'call':
      return `${tree.name}(${tree.args.map(printExpression).join(', ')})`;
  }
}
