import { type Scheme, makeMask } from '../../schemes/index';
import { compileExpression, integerValues, operatorValues, type Samples, supportLength } from '../../core/index';
import { operatorShape, type OperatorShape } from './operatorShape';
import { MAX_JOB_GRID_POINTS, MAX_LEVEL } from '../../core/budgets';

export interface OperatorInput {
  /** The schemes whose S f are computed, in drawing order. */
  readonly schemes: readonly Scheme[];
  /** f(x) as text; parsed here, in the worker. */
  readonly expression: string;
  readonly interval: readonly [number, number];
}

/** S f of one scheme on [a, b], with the samples it was built from and their sign-change counts. */
export interface OperatorCurve {
  readonly scheme: Scheme;
  readonly level: number;
  /** The nodes ξ_k = k + L/2 in [a, b] and f(ξ_k). */
  readonly samples: Samples;
  /** (S f)(x) exactly at x = i/M^level in [a, b]. */
  readonly values: Samples;
  /** Whether S f kept the monotonicity and convexity of the samples, with rounding-sized differences as zeros. */
  readonly shape: OperatorShape;
}

export interface OperatorOutput {
  /** f on an even grid of [a, b] for the thin line; NaN where f is not defined. */
  readonly f: Samples;
  readonly curves: readonly OperatorCurve[];
}

const F_POINTS = 801;

/** (S f)(x) = Σ_k f(ξ_k) φ(x − k) on [a, b] (22), (28) for each scheme, with f parsed from the expression. */
export function operator(input: OperatorInput): OperatorOutput {
  const f = compileExpression(input.expression);
  const [a, b] = input.interval;
  const fx = Float64Array.from({ length: F_POINTS }, (_, i) => a + ((b - a) * i) / (F_POINTS - 1));
  const curves = input.schemes.map((scheme): OperatorCurve => {
    const mask = makeMask(scheme);
    const M = mask.dilation;
    const level = Math.max(0, Math.min(MAX_LEVEL, Math.floor(Math.log(MAX_JOB_GRID_POINTS / (b - a)) / Math.log(M))));
    const values = operatorValues(f, mask, level, input.interval);
    const L = supportLength(mask);
    const samples = nodeSamples(f, L, a, b);
    // S f on [a, b] is built from every f(ξ_k) whose φ(x − k) reaches into (a, b): k from ⌊a⌋ − L + 1 to ⌈b⌉ − 1.
    const reach = nodeSamples(f, L, Math.floor(a) - L + 1 + L / 2, Math.ceil(b) - 1 + L / 2);
    const phiAbsSum = integerValues(mask).reduce((sum, v) => sum + Math.abs(v), 0);
    return { scheme, level, samples, values, shape: operatorShape(mask, { level, values, samples: reach, phiAbsSum }) };
  });
  return { f: { x: fx, y: fx.map(f) }, curves };
}

/** (ξ_k, f(ξ_k)) for the nodes ξ_k = k + L/2 that lie in [a, b]. */
function nodeSamples(f: (x: number) => number, L: number, a: number, b: number): Samples {
  const first = Math.ceil(a - L / 2);
  const last = Math.floor(b - L / 2);
  const x = Float64Array.from({ length: Math.max(0, last - first + 1) }, (_, i) => first + i + L / 2);
  return { x, y: x.map(f) };
}
