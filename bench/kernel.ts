import { bsplineMask, pitolliMask, subdivideOnce, type Mask } from '../src/core/index';
import { sequenceLength } from '../src/core/internal/step';
import { checkMask } from '../src/core/support';
import { timeTogether } from './timing';

export interface KernelRow {
  readonly mask: string;
  readonly taps: number;
  readonly outputDoubles: number;
  /** subdivideOnce(points, mask, { closed: true }), a fresh output array per call. */
  readonly subdivideDoublesPerSecond: number;
  /** subdivideOnce(points, mask, { closed: true, out }), reusing `out`. */
  readonly reuseDoublesPerSecond: number;
  /** Float64Array.prototype.set into an array of the output's size. */
  readonly copyDoublesPerSecond: number;
  readonly ratio: number;
  readonly reuseRatio: number;
}

const POINTS = 2 ** 16;

/** A closed polygon of n points on a wobbly circle. */
export function polygon(n: number): Float64Array {
  const p = new Float64Array(2 * n);
  for (let i = 0; i < n; i++) {
    const t = (2 * Math.PI * i) / n;
    const r = 1 + 0.1 * Math.sin(7 * t);
    p[2 * i] = r * Math.cos(t);
    p[2 * i + 1] = r * Math.sin(t);
  }
  return p;
}

/** Output doubles per second of one subdivision step against a plain copy of the same size, measured together. */
export function kernelRow(name: string, mask: Mask): KernelRow {
  const points = polygon(POINTS);
  const length = sequenceLength(POINTS, checkMask(mask), 1, true) * 2;
  const source = new Float64Array(length).fill(0.5);
  const target = new Float64Array(length);
  const out = new Float64Array(length);
  const copyOnce = () => {
    target.set(source);
    return target[length - 1]!;
  };
  // Each kernel is timed beside its own copy: the fresh arrays' garbage collections then fall in the fresh
  // rounds only, not in the reused ones.
  const [reuse, reuseCopy] = timeTogether([() => subdivideOnce(points, mask, { closed: true, out })[length - 1]!, copyOnce]);
  const [fresh, freshCopy] = timeTogether([() => subdivideOnce(points, mask, { closed: true })[length - 1]!, copyOnce]);
  const rate = (ms: number) => length / (ms / 1000);
  return {
    mask: name,
    taps: mask.coefficients.length,
    outputDoubles: length,
    subdivideDoublesPerSecond: rate(fresh!),
    reuseDoublesPerSecond: rate(reuse!),
    copyDoublesPerSecond: rate(reuseCopy!),
    ratio: freshCopy! / fresh!,
    reuseRatio: reuseCopy! / reuse!,
  };
}

/** The three kernels of the brief: Chaikin, ternary (17) and Pitolli h = 1/2, N = 6, M = 3. */
export function kernelBench(): KernelRow[] {
  return [
    kernelRow('Chaikin bsplineMask(2,2)', bsplineMask(2, 2)),
    kernelRow('ternary (17) bsplineMask(2,3)', bsplineMask(2, 3)),
    kernelRow('pitolliMask(0.5,6,3)', pitolliMask(0.5, 6, 3)),
  ];
}
