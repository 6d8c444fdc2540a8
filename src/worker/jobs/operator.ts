import { makeMask, operatorValues } from '../../core/index';
import type { MaskSource, Samples } from '../../core/types';

export interface OperatorInput {
  readonly scheme: MaskSource;
  /** Samples f(ξ_k) are taken from this piecewise-linear table of f (x ascending). */
  readonly fx: Float64Array;
  readonly fy: Float64Array;
  readonly interval: readonly [number, number];
  readonly level: number;
}

/** (S f)(x) on [a, b] for f given as a table (the function-mode panel replaces this with a parsed expression). */
export function operator(input: OperatorInput): Samples {
  const { fx, fy } = input;
  const f = (x: number): number => {
    let i = 1;
    while (i < fx.length - 1 && fx[i]! < x) i++;
    const x0 = fx[i - 1]!, x1 = fx[i]!;
    const t = x1 === x0 ? 0 : Math.min(1, Math.max(0, (x - x0) / (x1 - x0)));
    return fy[i - 1]! + t * (fy[i]! - fy[i - 1]!);
  };
  return operatorValues(f, makeMask(input.scheme), input.level, input.interval);
}
