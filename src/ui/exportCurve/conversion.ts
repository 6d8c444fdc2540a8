import { curvePoints, curveToBezier, curveToBSpline, type BezierPath, type BSplineForm, type Ends, type Mask } from '../../core/index';
import { drawingBox } from '../toolbar/svgDocument';
import type { Point } from '../../state/types';
import type { CurveExportOptions } from './options';
import { designTolerance, pageMap, type PageMap } from './pageMap';

/** The curve to export: the design's control points and mask, and how its ends behave. */
export interface CurveSource {
  readonly points: readonly Point[];
  readonly mask: Mask;
  readonly closed: boolean;
  readonly ends: Ends;
  /** The live curve's legend text, e.g. "limit curve, h = 0.5, N = 2, M = 3". */
  readonly label: string;
}

/** A curve ready to write: its Bézier path, its B-spline form where it is one, and the page it lands on. */
export interface CurveConversion {
  readonly source: CurveSource;
  readonly path: BezierPath;
  readonly spline: BSplineForm | null;
  readonly map: PageMap;
  /** The tolerance asked for, in design units. */
  readonly tolerance: number;
}

/** Points per span for the box: the box only sizes the page, so a coarse level serves. */
const BOX_DENSITY = 16;

export const flatPoints = (points: readonly Point[]): Float64Array => Float64Array.from(points.flat());

/** The box the page is cut to: the curve's, and the polygon's with the figure. */
export function exportBox(source: CurveSource, include: CurveExportOptions['include']) {
  let level = 0;
  while (source.mask.dilation ** level < BOX_DENSITY) level++;
  const curve = curvePoints(flatPoints(source.points), source.mask, level, { closed: source.closed, ends: source.ends });
  return drawingBox(include === 'figure' ? source.points : [], curve);
}

/** The curve as Béziers within the options' tolerance on the page they describe. Throws what curveToBezier throws. */
export function convertCurve(source: CurveSource, options: CurveExportOptions): CurveConversion {
  const map = pageMap(exportBox(source, options.include), options.size, options.sizeUnit);
  const tolerance = designTolerance(options, map);
  const points = flatPoints(source.points);
  const shape = { closed: source.closed, ends: source.ends };
  const path = curveToBezier(points, source.mask, { ...shape, tolerance });
  const spline = path.exact ? curveToBSpline(points, source.mask, shape) : null;
  return { source, path, spline, map, tolerance };
}
