/** A built-in function: how many arguments it takes and what it computes. */
export interface BuiltIn {
  readonly minArgs: number;
  readonly maxArgs: number;
  readonly apply: (args: readonly number[]) => number;
}

const unary = (fn: (x: number) => number): BuiltIn => ({ minArgs: 1, maxArgs: 1, apply: (args) => fn(args[0]!) });
const variadic = (fn: (...xs: number[]) => number): BuiltIn => ({ minArgs: 2, maxArgs: 16, apply: (args) => fn(...args) });

/**
 * Heaviside step with step(0) = 1/2: the midpoint of the jump, so that step(x) + step(−x) = 1 and the
 * samples of a step centred on a node ξ_k stay symmetric.
 */
export function heaviside(x: number): number {
  if (Number.isNaN(x)) return NaN;
  return x > 0 ? 1 : x < 0 ? 0 : 0.5;
}

/** The functions an expression may call. `if(c, a, b)` is not here: it is lazy and compiled on its own. */
export const BUILT_INS: ReadonlyMap<string, BuiltIn> = new Map<string, BuiltIn>([
  ['sin', unary(Math.sin)],
  ['cos', unary(Math.cos)],
  ['tan', unary(Math.tan)],
  ['asin', unary(Math.asin)],
  ['acos', unary(Math.acos)],
  ['atan', unary(Math.atan)],
  ['exp', unary(Math.exp)],
  // log is the natural logarithm, as in most programming languages; ln is the same function.
  ['log', unary(Math.log)],
  ['ln', unary(Math.log)],
  ['sqrt', unary(Math.sqrt)],
  ['abs', unary(Math.abs)],
  ['sign', unary((x) => (x === 0 ? 0 : Math.sign(x)))],
  ['floor', unary(Math.floor)],
  ['ceil', unary(Math.ceil)],
  ['step', unary(heaviside)],
  ['min', variadic(Math.min)],
  ['max', variadic(Math.max)],
  ['pow', { minArgs: 2, maxArgs: 2, apply: (args) => args[0]! ** args[1]! }],
]);

/** The name of the lazy conditional if(c, a, b): a when c ≠ 0, else b. */
export const IF = 'if';
