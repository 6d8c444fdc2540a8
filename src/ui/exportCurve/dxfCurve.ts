import type { BSplineForm } from '../../core/index';
import type { CurveConversion } from './conversion';
import { PX_PER_MM, type CurveExportOptions } from './options';
import { numberWriter } from './pageMap';

/** $INSUNITS: 4 is millimetres, 0 unitless (the px drawing). */
const INSUNITS = { mm: 4, px: 0 } as const;
/** SPLINE flags: 8 planar. */
const PLANAR = 8;

/** A spline of degree 3 whose pieces are the cubics: each inner knot three times, the ends four. */
export function cubicsAsSpline(segments: Float64Array): BSplineForm {
  const count = segments.length / 8;
  const controlPoints = new Float64Array(2 * (3 * count + 1));
  controlPoints[0] = segments[0]!;
  controlPoints[1] = segments[1]!;
  for (let k = 0; k < count; k++) controlPoints.set(segments.subarray(8 * k + 2, 8 * k + 8), 2 + 6 * k);
  const knots = [0, 0, 0, 0];
  for (let k = 1; k < count; k++) knots.push(k, k, k);
  knots.push(count, count, count, count);
  return { degree: 3, knots: Float64Array.from(knots), controlPoints, domain: [0, count] };
}

/**
 * The DXF file (R2000): a units header, the curve as one SPLINE (the exact B-spline where it is one, else the
 * fitted cubics), the curve again as an LWPOLYLINE within the tolerance for cutters that mis-draw splines, and with
 * the figure its control polygon. Coordinates y up as in the design, from the box's corner, in the size's unit.
 */
export function curveDxf(conversion: CurveConversion, polyline: Float64Array, options: Pick<CurveExportOptions, 'include' | 'sizeUnit'>): string {
  const { map, source } = conversion;
  const scale = options.sizeUnit === 'mm' ? map.pxPerUnit / PX_PER_MM : map.pxPerUnit;
  const write = numberWriter(Math.min(1e-4, (conversion.tolerance * scale) / 100));
  const X = (x: number): string => write((x - map.box.minX) * scale);
  const Y = (y: number): string => write((y - map.box.minY) * scale);
  const out: (string | number)[] = [];
  const group = (code: number, value: string | number): void => void out.push(code, value);
  group(0, 'SECTION'); group(2, 'HEADER');
  group(9, '$ACADVER'); group(1, 'AC1015');
  group(9, '$INSUNITS'); group(70, INSUNITS[options.sizeUnit]);
  group(9, '$MEASUREMENT'); group(70, 1);
  group(0, 'ENDSEC');
  group(0, 'SECTION'); group(2, 'ENTITIES');
  const spline = conversion.spline ?? cubicsAsSpline(conversion.path.segments);
  const controls = spline.controlPoints.length / 2;
  group(0, 'SPLINE'); group(8, 'curve'); group(100, 'AcDbEntity'); group(100, 'AcDbSpline');
  group(210, 0); group(220, 0); group(230, 1);
  group(70, PLANAR); group(71, spline.degree); group(72, spline.knots.length); group(73, controls); group(74, 0);
  group(42, '1e-10'); group(43, '1e-10');
  for (const knot of spline.knots) group(40, write(knot));
  for (let k = 0; k < controls; k++) {
    group(10, X(spline.controlPoints[2 * k]!)); group(20, Y(spline.controlPoints[2 * k + 1]!)); group(30, 0);
  }
  const lwpolyline = (layer: string, xy: ArrayLike<number>, closed: boolean): void => {
    group(0, 'LWPOLYLINE'); group(8, layer); group(100, 'AcDbEntity'); group(100, 'AcDbPolyline');
    group(90, xy.length / 2); group(70, closed ? 1 : 0); group(43, 0);
    for (let i = 0; i + 1 < xy.length; i += 2) {
      group(10, X(xy[i]!)); group(20, Y(xy[i + 1]!));
    }
  };
  lwpolyline('curve-polyline', polyline, source.closed);
  if (options.include === 'figure') lwpolyline('control-polygon', source.points.flat(), source.closed);
  group(0, 'ENDSEC');
  group(0, 'EOF');
  const lines: string[] = [];
  for (let i = 0; i < out.length; i += 2) lines.push(String(out[i]), String(out[i + 1]));
  return `${lines.join('\n')}\n`;
}
