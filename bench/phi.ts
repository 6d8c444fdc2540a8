import { bsplineMask, refinableValues, type Mask } from '../src/core/index';
import { timeTogether } from './timing';

export interface PhiRow {
  readonly mask: string;
  readonly level: number;
  /** Doubles in the result: x and y together. */
  readonly outputDoubles: number;
  readonly phiMs: number;
  readonly copyMs: number;
  /** φ time over copy time: the brief asks for at most 5. */
  readonly ratio: number;
}

/** The time of refinableValues(mask, level) against Float64Array.prototype.set of as many doubles, measured together. */
export function phiRow(name: string, mask: Mask, level: number): PhiRow {
  const { x, y } = refinableValues(mask, level);
  const doubles = x.length + y.length;
  const source = new Float64Array(doubles).fill(0.5);
  const target = new Float64Array(doubles);
  const [phiMs, copyMs] = timeTogether([
    () => refinableValues(mask, level).y[1]!,
    () => {
      target.set(source);
      return target[doubles - 1]!;
    },
  ], 11, 60);
  return { mask: name, level, outputDoubles: doubles, phiMs: phiMs!, copyMs: copyMs!, ratio: phiMs! / copyMs! };
}

/** The two φ cases of the brief: the cubic B-spline at level 16 and ternary (17) at level 10. */
export function phiBench(): PhiRow[] {
  return [
    phiRow('cubic B-spline bsplineMask(3,2)', bsplineMask(3, 2), 16),
    phiRow('ternary (17) bsplineMask(2,3)', bsplineMask(2, 3), 10),
  ];
}
