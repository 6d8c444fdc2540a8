import { bsplineMask, refinableValues, type Mask } from '../src/core/index';
import { timeTogether } from './timing';

export interface PhiRow {
  readonly mask: string;
  readonly level: number;
  /** Doubles in the result: x and y together. */
  readonly outputDoubles: number;
  /** refinableValues(mask, level, { out }) into reused arrays, as the worker calls it. */
  readonly phiMs: number;
  /** refinableValues(mask, level) with fresh arrays. */
  readonly freshMs: number;
  readonly copyMs: number;
  /** φ (into out) time over copy time: the issue asks for at most 5. */
  readonly ratio: number;
  readonly freshRatio: number;
}

/**
 * The time of refinableValues(mask, level, { out }) into reused arrays, and with fresh ones, against
 * Float64Array.prototype.set of as many doubles, measured together.
 */
export function phiRow(name: string, mask: Mask, level: number): PhiRow {
  const { x, y } = refinableValues(mask, level);
  const doubles = x.length + y.length;
  const out = { x: new Float64Array(x.length), y: new Float64Array(y.length) };
  const source = new Float64Array(doubles).fill(0.5);
  const target = new Float64Array(doubles);
  const copyOnce = () => {
    target.set(source);
    return target[doubles - 1]!;
  };
  // As in the kernel bench, each variant beside its own copy, so that fresh arrays' collections stay in their rounds.
  const [phiMs, copyMs] = timeTogether([() => refinableValues(mask, level, { out }).y[1]!, copyOnce], 11, 60);
  const [freshMs, freshCopyMs] = timeTogether([() => refinableValues(mask, level).y[1]!, copyOnce], 11, 60);
  return { mask: name, level, outputDoubles: doubles, phiMs: phiMs!, freshMs: freshMs!, copyMs: copyMs!, ratio: phiMs! / copyMs!, freshRatio: freshMs! / freshCopyMs! };
}

/** The two φ cases of the brief: the cubic B-spline at level 16 and ternary (17) at level 10. */
export function phiBench(): PhiRow[] {
  return [
    phiRow('cubic B-spline bsplineMask(3,2)', bsplineMask(3, 2), 16),
    phiRow('ternary (17) bsplineMask(2,3)', bsplineMask(2, 3), 10),
  ];
}
