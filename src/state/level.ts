import { curveLayout, minimumPoints, supportLength, type CurveLayout, type Mask } from '../core/index';
import { MAX_CURVE_POINTS, MAX_LEVEL, MAX_OVERLAY_LEVEL } from '../core/budgets';
import type { Design } from './types';
import { t } from '../i18n/catalog';

/** The level the curve is drawn at, whether the design's level had to be lowered, and why. */
export interface ResolvedLevel {
  readonly level: number;
  readonly capped: boolean;
  readonly note?: string;
}

/** Fewest φ samples drawn: enough for a smooth plot of φ at any support. */
const PHI_SAMPLES = 1024;

/** The curve's layout at `level`; a design with too few points (the frame reports it) is laid out as one with the fewest. */
function layoutAt(design: Design, mask: Mask, level: number): CurveLayout {
  const n = Math.max(design.points.length, minimumPoints(mask, design.closed));
  return curveLayout(n, mask, level, design.closed, design.ends);
}

/** The highest level whose curve has at most 2^18 points and whose subdivided polygon stays within 2^21 points. */
export function maxLevel(design: Design, mask: Mask): number {
  let level = 0;
  for (; level < MAX_LEVEL; level++) {
    const next = layoutAt(design, mask, level + 1);
    if (next.count > MAX_CURVE_POINTS || next.polygonPoints > MAX_CURVE_POINTS * 8) break;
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

/**
 * The longest drawn segment 'auto' allows, in CSS px. A chord of 2 px strays from a circle of radius r by
 * 1/(2r) px, which no eye sees for r above a few pixels, while 1 px segments cost twice (M = 2) or three
 * times (M = 3) the points to compute, to send to the screen and to stroke on every frame.
 */
export const AUTO_SEGMENT_PX = 2;

/** The smallest level J at which one span of the curve, drawn at pixelsPerUnit, is cut into segments of at most AUTO_SEGMENT_PX. */
export function autoLevel(design: Design, pixelsPerUnit: number, mask: Mask): number {
  let segment = (polygonLength(design) * pixelsPerUnit) / layoutAt(design, mask, 0).spans;
  let level = 0;
  while (segment > AUTO_SEGMENT_PX && level < MAX_LEVEL) {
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
 * The level to draw: 'auto' refines until segments are at most AUTO_SEGMENT_PX; either way the level is lowered, with
 * capped = true and a note, when the curve would exceed 2^18 points.
 */
export function resolveLevel(design: Design, pixelsPerUnit: number, mask: Mask): ResolvedLevel {
  if (!(pixelsPerUnit > 0 && Number.isFinite(pixelsPerUnit))) {
    throw new RangeError(`pixelsPerUnit must be a positive finite number, got ${String(pixelsPerUnit)}.`);
  }
  const wanted = design.level === 'auto' ? autoLevel(design, pixelsPerUnit, mask) : design.level;
  const cap = maxLevel(design, mask);
  if (wanted <= cap) return { level: wanted, capped: false };
  const { count } = layoutAt(design, mask, wanted);
  return { level: cap, capped: true, note: t('change.levelCapped', { wanted: String(wanted), count: scientific(count), cap: String(cap) }) };
}

/** The smallest level J with L·M^J ≥ 1024, so that φ on [0, L] is drawn from at least 1024 samples. */
export function phiLevel(mask: Mask): number {
  const L = supportLength(mask);
  let level = 0;
  while (L * mask.dilation ** level < PHI_SAMPLES) level++;
  return level;
}

/**
 * The lowest level whose curve has at least `points` points, and at most MAX_OVERLAY_LEVEL: for curves drawn beside
 * the live one (overlays, sweeps, thumbnails), which need a smooth outline, not the live curve's pixel budget.
 */
export function sampleLevel(design: Design, mask: Mask, points: number): number {
  let level = 0;
  while (level < MAX_OVERLAY_LEVEL && layoutAt(design, mask, level).count < points) level++;
  return level;
}
