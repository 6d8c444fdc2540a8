import { describe, expect, it } from 'vitest';
import { bsplineMask, curvePoints, gppMask, pitolliMask, type Ends, type Mask } from '../../../../src/core/index';
import { convertCurve, type CurveSource } from '../../../../src/ui/exportCurve/conversion';
import { curveCopyText, curveFileText } from '../../../../src/ui/exportCurve/curveFile';
import { DEFAULT_CURVE_EXPORT, type CurveExportOptions } from '../../../../src/ui/exportCurve/options';
import type { DrawingPalette } from '../../../../src/ui/toolbar/svgDocument';
import { designMap, dxfLayer, lwpolylineVertices, readDxf, splinePoints, svgPathPoints, tikzCurve, twoSided, type XY } from '../../../shared/curveFiles';

const PALETTE: DrawingPalette = { curve: '#1d4ed8', control: '#6b7280', paper: '#ffffff', ink: '#111827', overlay: '#9ca3af', pins: ['#b91c1c'] };
const PI_C: XY[] = [[0, 0], [1, 0], [0.5, 2 / 3], [1, 1], [0, 1]];
const WAVE: XY[] = [[0, 0], [1, 2], [2, -1], [3, 1.5], [4, 0], [5, 2]];

interface Case { readonly name: string; readonly points: XY[]; readonly mask: Mask; readonly closed: boolean; readonly ends: Ends; readonly degree: number | null }
const CASES: Case[] = [
  { name: 'cubic B-spline, closed', points: PI_C, mask: bsplineMask(3, 2), closed: true, ends: 'free', degree: 3 },
  { name: 'quadratic B-spline M=3, open, interpolated ends', points: WAVE, mask: bsplineMask(2, 3), closed: false, ends: 'interpolate', degree: 2 },
  { name: 'Pitolli h=0.5 N=2 M=3 (the default), closed', points: PI_C, mask: pitolliMask(0.5, 2, 3), closed: true, ends: 'free', degree: null },
  { name: 'GPP, open, free ends', points: WAVE, mask: gppMask(2, 1.5), closed: false, ends: 'free', degree: null },
];

/** The exact curve, densely: at least 729 points per span. */
function exactCurve(c: Case): XY[] {
  let level = 0;
  while (c.mask.dilation ** level < 700) level++;
  const xy = curvePoints(Float64Array.from(c.points.flat()), c.mask, level, { closed: c.closed, ends: c.ends });
  const out: XY[] = [];
  for (let i = 0; i < xy.length; i += 2) out.push([xy[i]!, xy[i + 1]!]);
  if (c.closed) out.push(out[0]!);
  return out;
}

const source = (c: Case): CurveSource => ({ points: c.points, mask: c.mask, closed: c.closed, ends: c.ends, label: 'limit curve' });
const unitLength = (map: (p: XY) => XY): number => {
  const [a, b] = [map([0, 0]), map([1, 0])];
  return Math.hypot(b[0] - a[0], b[1] - a[1]);
};

describe('Export curve files read back as the exact curve, within the tolerance', () => {
  for (const c of CASES) {
    for (const sizeUnit of ['px', 'mm'] as const) {
      const options: CurveExportOptions = { ...DEFAULT_CURVE_EXPORT, include: 'figure', sizeUnit, size: sizeUnit === 'mm' ? 150 : 800, tolerance: 0.1, toleranceUnit: 'px' };
      const conversion = convertCurve(source(c), options);
      const exact = exactCurve(c);

      it(`SVG (${sizeUnit}): ${c.name}`, () => {
        const svg = curveSvg(options);
        expect(svg.match(/<svg/g)).toHaveLength(1);
        expect(svg).not.toMatch(/transform|scale\(/);
        const root = /<svg[^>]*width="([\d.]+)(mm|px)" height="([\d.]+)(mm|px)" viewBox="0 0 ([\d.]+) ([\d.]+)"/.exec(svg)!;
        expect(root).not.toBeNull();
        expect(root[2]).toBe(sizeUnit);
        expect(root[4]).toBe(sizeUnit);
        // One user unit is one CSS px: the width in its unit is the viewBox's width.
        expect(Number(root[1]) * (sizeUnit === 'mm' ? 96 / 25.4 : 1)).toBeCloseTo(Number(root[5]), 1);
        const d = /<path class="curve" d="([^"]+)"[^>]*stroke-width="([\d.]+)"/.exec(svg)!;
        expect(Number(d[2])).toBeGreaterThanOrEqual(1);
        const path = svgPathPoints(d[1]!);
        expect(path.subpaths).toBe(1);
        expect(path.closed).toBe(c.closed);
        expect(path.cubics).toBe(conversion.path.segments.length / 8);
        const circles = [...svg.matchAll(/<circle cx="([-\d.]+)" cy="([-\d.]+)"/g)].map((m): XY => [Number(m[1]), Number(m[2])]);
        const map = designMap(circles, c.points, true);
        // 0.1 px in design units: one px of the file is unitLength(map) design units.
        const tolerance = 0.1 * unitLength(map);
        expect(twoSided(path.points.map(map), exact, 2 * tolerance)).toBeLessThanOrEqual(tolerance * 1.02);
        expect(curveCopyText(conversion, { ...options, format: 'svg' }, PALETTE)).toBe(d[1]);
      });

      it(`DXF (${sizeUnit}): ${c.name}`, () => {
        const dxf = readDxf(curveFileText(conversion, { ...options, format: 'dxf' }, PALETTE));
        expect(dxf.header.get('$INSUNITS')).toBe(sizeUnit === 'mm' ? '4' : '0');
        const spline = dxf.entities.filter((e) => e.type === 'SPLINE');
        expect(spline).toHaveLength(1);
        const polylines = dxf.entities.filter((e) => e.type === 'LWPOLYLINE');
        const polygon = lwpolylineVertices(polylines.find((e) => dxfLayer(e) === 'control-polygon')!);
        expect(polygon.closed).toBe(c.closed);
        const map = designMap(polygon.vertices, c.points, false);
        const pxInFile = sizeUnit === 'mm' ? 25.4 / 96 : 1;
        const tolerance = 0.1 * pxInFile * unitLength(map);
        const read = splinePoints(spline[0]!);
        if (c.degree !== null) expect(read.degree).toBe(c.degree);
        expect(twoSided(read.points.map(map), exact, 2 * tolerance)).toBeLessThanOrEqual(tolerance * 1.02);
        const line = lwpolylineVertices(polylines.find((e) => dxfLayer(e) === 'curve-polyline')!);
        expect(line.closed).toBe(c.closed);
        const vertices = line.vertices.map(map);
        expect(twoSided(c.closed ? [...vertices, vertices[0]!] : vertices, exact, 2 * tolerance)).toBeLessThanOrEqual(tolerance * 1.02);
        // Within the tolerance, and not needlessly dense: far fewer vertices than exact points.
        expect(vertices.length).toBeLessThan(exact.length / 4);
      });

      it(`TikZ (${sizeUnit}): ${c.name}`, () => {
        const code = curveFileText(conversion, { ...options, format: 'tikz' }, PALETTE);
        expect(code).toMatch(/\\begin\{tikzpicture\}[\s\S]*\\end\{tikzpicture\}/);
        const read = tikzCurve(code);
        expect(read.cubics).toBe(conversion.path.segments.length / 8);
        expect(read.closed).toBe(c.closed);
        const map = designMap(read.polygon, c.points, false);
        // The file is in cm: 0.1 px is 0.1 · 2.54 / 96 cm.
        const tolerance = ((0.1 * 2.54) / 96) * unitLength(map);
        expect(twoSided(read.points.map(map), exact, 2 * tolerance)).toBeLessThanOrEqual(tolerance * 1.02);
        const longest = Math.max(...read.polygon.flat());
        expect(longest).toBeLessThanOrEqual(sizeUnit === 'mm' ? 15 : (800 * 2.54) / 96);
        expect(curveCopyText(conversion, { ...options, format: 'tikz' }, PALETTE)).toBe(code);
      });

      function curveSvg(o: CurveExportOptions): string {
        return curveFileText(conversion, { ...o, format: 'svg' }, PALETTE);
      }
    }
  }

  it('the curve-only SVG is the curve, its longer side the size asked for', () => {
    const c = CASES[2]!;
    const conversion = convertCurve(source(c), { ...DEFAULT_CURVE_EXPORT, size: 640 });
    const svg = curveFileText(conversion, { ...DEFAULT_CURVE_EXPORT, size: 640 }, PALETTE);
    expect(svg).not.toMatch(/<circle|class="polygon"|<text/);
    const box = /viewBox="0 0 ([\d.]+) ([\d.]+)"/.exec(svg)!;
    expect(Math.max(Number(box[1]), Number(box[2]))).toBeCloseTo(640, 6);
    const path = svgPathPoints(/<path class="curve" d="([^"]+)"/.exec(svg)![1]!);
    // The curve fills the page but for its margin: y down, inside the box.
    for (const [x, y] of path.points) {
      expect(x).toBeGreaterThan(0);
      expect(y).toBeGreaterThan(0);
      expect(x).toBeLessThan(Number(box[1]));
      expect(y).toBeLessThan(Number(box[2]));
    }
  });
});
