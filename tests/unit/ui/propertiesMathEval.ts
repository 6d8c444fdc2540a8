import { binomial as choose } from '../../../src/core/internal/binomial';
import type { MathNode } from '../../../src/schemes/mathTree';

/** What the identifiers of a formula stand for; b is the B-spline mask b_{k,N,M}. */
export interface Env {
  readonly [name: string]: number | ((indices: number[]) => number);
}

/**
 * Evaluates a formula tree as arithmetic, independently of how it was built: + − · and juxtaposition,
 * ( ) and [ ] groups, powers, fractions, binomials and b_{…}. Used to check that a shown formula is the mask.
 */
export function evaluate(node: MathNode, env: Env): number {
  switch (node.tag) {
    case 'mn':
      return Number(node.text.replace('−', '-'));
    case 'mi': {
      const value = env[node.text];
      if (typeof value !== 'number') throw new Error(`no value for ${node.text}`);
      return value;
    }
    case 'mo':
      throw new Error(`operator ${node.text} out of place`);
    case 'mrow':
      return expression([...node.children], env);
    case 'msup':
      return evaluate(node.children[0], env) ** evaluate(node.children[1], env);
    case 'mfrac':
      return evaluate(node.children[0], env) / evaluate(node.children[1], env);
    case 'binomial':
      return choose(evaluate(node.children[0], env), evaluate(node.children[1], env));
    case 'msub': {
      const [base, index] = node.children;
      if (base.tag !== 'mi' || base.text !== 'b') throw new Error('only b_{…} is evaluated');
      const b = env.b;
      if (typeof b !== 'function') throw new Error('no b');
      const parts = index.tag === 'mrow' ? split(index.children, ',') : [[index]];
      return b(parts.map((part) => expression(part, env)));
    }
  }
}

/** The right-hand side of "left = right" (the whole row when it has no =). */
export function rightSide(node: MathNode): MathNode {
  if (node.tag !== 'mrow') return node;
  const i = node.children.findIndex((c) => c.tag === 'mo' && c.text === '=');
  return { tag: 'mrow', children: node.children.slice(i + 1) };
}

/** Lines of one formula joined into one row (a second line continues the first after a +). */
export function joinLines(lines: readonly MathNode[]): MathNode {
  return { tag: 'mrow', children: lines.flatMap((line) => (line.tag === 'mrow' ? line.children : [line])) };
}

function split(tokens: readonly MathNode[], separator: string): MathNode[][] {
  const parts: MathNode[][] = [[]];
  for (const t of tokens) {
    if (t.tag === 'mo' && t.text === separator) parts.push([]);
    else parts[parts.length - 1]!.push(t);
  }
  return parts;
}

const isOp = (t: MathNode | undefined, ...ops: string[]): boolean => t?.tag === 'mo' && ops.includes(t.text);

function expression(tokens: MathNode[], env: Env): number {
  let i = 0;
  const sum = (): number => {
    let sign = 1;
    if (isOp(tokens[i], '−')) {
      sign = -1;
      i++;
    }
    let value = sign * product();
    while (isOp(tokens[i], '+', '−')) {
      const minus = isOp(tokens[i], '−');
      i++;
      value += (minus ? -1 : 1) * product();
    }
    return value;
  };
  const product = (): number => {
    let value = factor();
    while (i < tokens.length && !isOp(tokens[i], '+', '−', ')', ']')) {
      if (isOp(tokens[i], '·')) i++;
      value *= factor();
    }
    return value;
  };
  const factor = (): number => {
    const t = tokens[i++];
    if (t === undefined) throw new Error('formula ends early');
    if (isOp(t, '(', '[')) {
      const value = sum();
      if (!isOp(tokens[i], ')', ']')) throw new Error('unclosed group');
      i++;
      return value;
    }
    return evaluate(t, env);
  };
  const value = sum();
  if (i !== tokens.length) throw new Error(`unparsed tokens from ${i}`);
  return value;
}
