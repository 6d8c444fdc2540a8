import { type Mask, supportLength } from '../core/index';
import { sequenceLength } from '../core/internal/step';
import { MAX_CURVE_POINTS, MAX_LEVEL } from './limits';
import type { Design } from './types';

/** The level the curve is drawn at, whether the design's level had to be lowered, and why. */
export interface ResolvedLevel {
  readonly level: number;
  readonly capped: boolean;
  readonly note?: string;
}

/** Fewest φ samples drawn: enough for a smooth plot of φ at any support. */
const PHI_SAMPLES = 1024;

/** Number of limit-curve points at level J: n·M^J closed, (n − L + 1)·M^J + 1 open. */
export function curvePointCount(design: Design, mask: Mask, level: number): number {
  const n = design.points.length;
  const grow = mask.dilation ** level;
  return design.closed ? n * grow : Math.max(1, n - supportLength(mask) + 1) * grow + 1;
}

/** The highest level whose curve has at most 2^18 points and whose subdivided polygon stays within 2^21 points. */
export function maxLevel(design: Design, mask: Mask): number {
  let level = 0;
  while (
    level < MAX_LEVEL &&
    curvePointCount(design, mask, level + 1) <= MAX_CURVE_POINTS &&
    sequenceLength(design.points.length, mask, level + 1, design.closed) <= MAX_CURVE_POINTS * 8
  ) {
    level++;
  }
  return level;
}

function polygonLength(design: Design): number {
  const { points, closed } = design;
  let length = 0;
  for (let i = 1; i < points.length; i++) length += Math.hypot(points[i]![0] - points[i - 1]![0], points[i]![1] - points[i - 1]![1]);
  if (closed && points.length > 1) length += Math.hypot(points[0]![0] - points[points.length - 1]![0], points[0]![1] - points[points.length - 1]![1]);
  return length;
}

/** The smallest level J at which one span of the curve, drawn at pixelsPerUnit, is cut into segments of about 1 px. */
export function autoLevel(design: Design, pixelsPerUnit: number, mask: Mask): number {
  const n = design.points.length;
  const spans = design.closed ? n : Math.max(1, n - supportLength(mask) + 1);
  let segment = (polygonLength(design) * pixelsPerUnit) / spans;
  let level = 0;
  while (segment > 1 && level < MAX_LEVEL) {
    segment /= mask.dilation;
    level++;
  }
  return level;
}

const scientific = (x: number): string => {
  if (x < 1e5) return String(x);
  const [mantissa, exponent] = x.toExponential(1).split('e+');
  return `${mantissa}·10^${exponent}`;
};

/**
 * The level to draw: 'auto' refines until segments are about 1 px; either way the level is lowered, with
 * capped = true and a note, when the curve would exceed 2^18 points.
 */
export function resolveLevel(design: Design, pixelsPerUnit: number, mask: Mask): ResolvedLevel {
  if (!(pixelsPerUnit > 0 && Number.isFinite(pixelsPerUnit))) {
    throw new RangeError(`pixelsPerUnit must be a positive finite number, got ${String(pixelsPerUnit)}.`);
  }
  const wanted = design.level === 'auto' ? autoLevel(design, pixelsPerUnit, mask) : design.level;
  const cap = maxLevel(design, mask);
  if (wanted <= cap) return { level: wanted, capped: false };
  const count = curvePointCount(design, mask, wanted);
  return { level: cap, capped: true, note: `level ${wanted} would draw ${scientific(count)} points; drawing level ${cap}` };
}

/** The smallest level J with L·M^J ≥ 1024, so that φ on [0, L] is drawn from at least 1024 samples. */
export function phiLevel(mask: Mask): number {
  const L = supportLength(mask);
  let level = 0;
  while (L * mask.dilation ** level < PHI_SAMPLES) level++;
  return level;
}
