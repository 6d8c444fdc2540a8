import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { curveSvgDocument as withPalette, drawingBox, OUTPUT_SIZE, type CurveDrawing } from '../../../../src/ui/toolbar/svgDocument';
import type { Point } from '../../../../src/state/types';

/** The value of attribute `name` on the first element whose tag or class matches `where`. */
function attribute(svg: string, where: RegExp, name: string): string {
  const tag = svg.match(where)?.[0];
  if (tag === undefined) throw new Error(`no element matches ${String(where)}`);
  const value = tag.match(new RegExp(`\\s${name}="([^"]*)"`))?.[1];
  if (value === undefined) throw new Error(`the element has no ${name}`);
  return value;
}

const pathOf = (svg: string, className: string): string => attribute(svg, new RegExp(`<path class="${className}"[^>]*>`), 'd');

function pathPoints(d: string): number[][] {
  return [...d.matchAll(/[MLC ](-?[\d.e+-]+),(-?[\d.e+-]+)/g)].map((m) => [Number(m[1]), Number(m[2])]);
}

/** The page-to-design map the polygon carries, applied to page point (u, v). */
function toDesign(svg: string): (u: number, v: number) => [number, number] {
  const [a, , , d, e, f] = attribute(svg, /<path class="polygon"[^>]*>/, 'data-to-design').match(/matrix\(([^)]*)\)/)![1]!.split(' ').map(Number) as number[];
  return (u, v) => [a! * u + e!, d! * v + f!];
}

const PALETTE = {
  curve: 'rgb(1, 2, 3)', control: 'rgb(4, 5, 6)', paper: 'rgb(7, 8, 9)', ink: 'rgb(10, 11, 12)', overlay: 'rgb(13, 14, 15)',
  pins: ['rgb(16, 17, 18)', 'rgb(19, 20, 21)', 'rgb(22, 23, 24)', 'rgb(25, 26, 27)'],
};
const LIGHT_PALETTE = PALETTE;
const curveSvgDocument = (drawing: CurveDrawing): string => withPalette(drawing, PALETTE);

const square: Point[] = [[0, 0], [2, 0], [2, 1], [0, 1]];
const ROOT = /<svg xmlns[^>]*>/;

describe('curveSvgDocument', () => {
  it('paints the curve, the polygon and the points in the palette it is given, nothing else', () => {
    const svg = curveSvgDocument({ points: square, closed: true, curve: new Float64Array([1, 0.25, 1.5, 0.5]), title: 't' });
    expect(attribute(svg, /<path class="curve"[^>]*>/, 'stroke')).toBe(PALETTE.curve);
    expect(attribute(svg, /<path class="polygon"[^>]*>/, 'stroke')).toBe(PALETTE.control);
    expect(attribute(svg, /<g class="control-points"[^>]*>/, 'fill')).toBe(PALETTE.paper);
    expect(attribute(svg, /<g class="control-points"[^>]*>/, 'stroke')).toBe(PALETTE.control);
    expect(svg).not.toMatch(/#[0-9a-f]{3,8}\b/i);
  });

  it('is a standalone SVG file with a namespace, a viewBox, a title and no script or style sheet', () => {
    const svg = curveSvgDocument({ points: square, closed: true, curve: new Float64Array([1, 0.25, 1.5, 0.5]), title: 'Pitolli' });
    expect(svg.startsWith('<?xml version="1.0" encoding="UTF-8"?>\n<svg xmlns="http://www.w3.org/2000/svg"')).toBe(true);
    expect(svg).toContain('<title>Pitolli</title>');
    expect(svg).not.toMatch(/<script|<style|on\w+=|javascript:|<foreignObject/i);
    expect(svg.trimEnd().endsWith('</svg>')).toBe(true);
  });

  it('frames the 2 × 1 square with a 5 % margin of its longer side in one flat viewBox of px, y down, nothing nested or flipped', () => {
    const svg = curveSvgDocument({ points: square, closed: true, curve: null, title: 't' });
    // Margin 0.1: x from −0.1 to 2.1 and y from −0.1 to 1.1, 800 px for 2.2 units.
    const height = Math.round((OUTPUT_SIZE * 1.2) / 2.2);
    expect(attribute(svg, ROOT, 'viewBox')).toBe(`0 0 ${OUTPUT_SIZE} ${height}`);
    expect(attribute(svg, ROOT, 'width')).toBe(`${OUTPUT_SIZE}px`);
    expect(attribute(svg, ROOT, 'height')).toBe(`${height}px`);
    expect(svg.match(/<svg\b/g)).toHaveLength(1);
    expect(svg).not.toMatch(/scale\(|transform=/);
  });

  it('writes the polygon on the page, y down, closed with Z only for a closed curve, and maps it back to the design', () => {
    const closed = curveSvgDocument({ points: square, closed: true, curve: null, title: 't' });
    const k = OUTPUT_SIZE / 2.2;
    const expected = square.map(([x, y]) => [(x + 0.1) * k, (1.1 - y) * k]);
    const written = pathPoints(pathOf(closed, 'polygon'));
    written.forEach(([u, v], i) => {
      expect(u).toBeCloseTo(expected[i]![0]!, 4);
      expect(v).toBeCloseTo(expected[i]![1]!, 4);
      const [x, y] = toDesign(closed)(u!, v!);
      expect(x).toBeCloseTo(square[i]![0], 6);
      expect(y).toBeCloseTo(square[i]![1], 6);
    });
    expect(pathOf(closed, 'polygon').endsWith('Z')).toBe(true);
    const open = curveSvgDocument({ points: square, closed: false, curve: null, title: 't' });
    expect(pathOf(open, 'polygon').endsWith('Z')).toBe(false);
  });

  it('draws one circle per control point at its coordinates', () => {
    const svg = curveSvgDocument({ points: square, closed: true, curve: null, title: 't' });
    const circles = [...svg.matchAll(/<circle cx="([^"]+)" cy="([^"]+)"/g)].map((m) => toDesign(svg)(Number(m[1]), Number(m[2])));
    expect(circles.length).toBe(square.length);
    circles.forEach(([x, y], i) => {
      expect(x).toBeCloseTo(square[i]![0], 6);
      expect(y).toBeCloseTo(square[i]![1], 6);
    });
  });

  it('has no curve path when no curve was computed', () => {
    const svg = curveSvgDocument({ points: square, closed: true, curve: null, title: 't' });
    expect(svg).not.toContain('class="curve"');
  });

  it('escapes markup in the title', () => {
    const svg = curveSvgDocument({ points: square, closed: true, curve: null, title: '<script>"a" & b</script>' });
    expect(svg).toContain('<title>&lt;script&gt;&quot;a&quot; &amp; b&lt;/script&gt;</title>');
    expect(svg).not.toContain('<script');
  });

  it('sizes strokes in px, whatever the size of the design', () => {
    const curve = new Float64Array([0, 0, 2, 1]);
    const one = curveSvgDocument({ points: square, closed: true, curve, title: 't' });
    expect(attribute(one, /<path class="curve"[^>]*>/, 'stroke-width')).toBe('2.5');
    expect(attribute(one, /<path class="polygon"[^>]*>/, 'stroke-width')).toBe('1');
    const big = square.map(([x, y]) => [1000 * x, 1000 * y] as const);
    const thousand = curveSvgDocument({ points: big, closed: true, curve: curve.map((v) => 1000 * v), title: 't' });
    expect(attribute(thousand, /<path class="curve"[^>]*>/, 'stroke-width')).toBe('2.5');
  });

  it('draws the curve as its cubics where the drawing has them: M, one C per cubic, Z when closed', () => {
    const bezier = Float64Array.of(0, 0, 1, 0, 2, 0.5, 2, 1, 2, 1, 1, 1, 0, 0.5, 0, 0);
    const svg = curveSvgDocument({ points: square, closed: true, curve: new Float64Array([0, 0, 2, 1]), bezier, title: 't' });
    const d = pathOf(svg, 'curve');
    expect(d.match(/C/g)).toHaveLength(2);
    expect(d).toMatch(/^M[^MLC]+C.*Z$/);
    expect(d).not.toContain('L');
    const back = pathPoints(d).map(([u, v]) => toDesign(svg)(u!, v!));
    // M, then each C's two controls and end.
    const expected = [[0, 0], [1, 0], [2, 0.5], [2, 1], [1, 1], [0, 0.5], [0, 0]];
    expect(back.length).toBe(expected.length);
    back.forEach(([x, y], i) => {
      expect(x).toBeCloseTo(expected[i]![0]!, 6);
      expect(y).toBeCloseTo(expected[i]![1]!, 6);
    });
  });

  it('keeps every curve coordinate to within 1e-7 of the extent, inside the viewBox', () => {
    const coordinate = fc.double({ min: -1e6, max: 1e6, noNaN: true, noDefaultInfinity: true });
    const pointArb = fc.tuple(coordinate, coordinate);
    fc.assert(
      fc.property(fc.array(pointArb, { minLength: 1, maxLength: 12 }), fc.array(pointArb, { minLength: 2, maxLength: 12 }), (points, curvePoints) => {
        const curve = Float64Array.from(curvePoints.flat());
        const svg = curveSvgDocument({ points, closed: false, curve, title: 't' });
        const [, , width, height] = attribute(svg, ROOT, 'viewBox').split(' ').map(Number) as [number, number, number, number];
        const box = drawingBox(points, curve);
        const extent = Math.max(box.width, box.height);
        const written = pathPoints(pathOf(svg, 'curve'));
        expect(written.length).toBe(curvePoints.length);
        written.forEach(([u, v], i) => {
          const [x, y] = toDesign(svg)(u!, v!);
          const [ex, ey] = curvePoints[i]!;
          expect(Math.abs(x - ex)).toBeLessThanOrEqual(extent * 2e-7);
          expect(Math.abs(y - ey)).toBeLessThanOrEqual(extent * 2e-7);
          expect(u!).toBeGreaterThanOrEqual(0);
          expect(u!).toBeLessThanOrEqual(width + 1);
          expect(v!).toBeGreaterThanOrEqual(0);
          expect(v!).toBeLessThanOrEqual(height + 1);
        });
      }),
    );
  });
});

describe('curveSvgDocument with overlays (Export SVG of a figure)', () => {
  const overlays = [
    { label: 'h = 0.75', curve: new Float64Array([0, 0, 3, 2]), closed: false, style: 'solid', weight: 'normal' },
    { label: 'h = 0.5', curve: new Float64Array([0, 0, 1, 1]), closed: false, style: 'dashed', weight: 'normal' },
    { label: 'Pin 2: Pitolli h = 0.3', curve: new Float64Array([0, 0, 1, 0.5]), closed: false, style: 'dashed', weight: 'normal', pin: 2 },
  ] as const;
  const link = 'https://example.org/ripplet/#family=pitolli&h=0.75&N=2&M=2&fig=pitolli-4&sweep=0.75,0.5';
  const svg = curveSvgDocument({
    points: square, closed: true, curve: new Float64Array([1, 0.25, 1.5, 0.5]), title: 'Pitolli', overlays,
    curveLabel: 'limit curve, h = 0.75, N = 2, M = 2', parameters: 'Pitolli Fig. 4 · Pitolli: h = 0.75, N = 2, M = 2', link,
  });

  it('draws every overlay under the live curve, each with its label, a pin in its own colour', () => {
    const paths = [...svg.matchAll(/<path class="(overlay[^"]*)" data-label="([^"]*)"[^>]*stroke="([^"]*)"/g)].map((m) => [m[1], m[2], m[3]]);
    expect(paths).toEqual([
      ['overlay', 'h = 0.75', LIGHT_PALETTE.overlay],
      ['overlay', 'h = 0.5', LIGHT_PALETTE.overlay],
      ['overlay pin', 'Pin 2: Pitolli h = 0.3', LIGHT_PALETTE.pins[1]],
    ]);
    expect(svg.indexOf('class="overlay"')).toBeLessThan(svg.indexOf('class="curve"'));
    expect(attribute(svg, /<path class="overlay" data-label="h = 0.5"[^>]*>/, 'stroke-dasharray')).not.toBe('');
    // The overlays widen the box: x reaches 3 and y 2, so the drawing is 3.3 × 2.3 units at 800 px for 3.3.
    const drawn = pathPoints(attribute(svg, /<path class="overlay" data-label="h = 0.75"[^>]*>/, 'd')).map(([u, v]) => toDesign(svg)(u!, v!));
    expect(drawn[1]![0]).toBeCloseTo(3, 6);
    expect(drawn[1]![1]).toBeCloseTo(2, 6);
    expect(attribute(svg, ROOT, 'width')).toBe(`${OUTPUT_SIZE}px`);
  });

  it('holds a legend of the curve, the polygon and every overlay, and the parameters, as text outside the data', () => {
    const texts = [...svg.matchAll(/<text [^>]*>([^<]*)<\/text>/g)].map((m) => m[1]);
    expect(texts).toEqual([
      'Pitolli Fig. 4 · Pitolli: h = 0.75, N = 2, M = 2',
      'limit curve, h = 0.75, N = 2, M = 2', 'control polygon', 'h = 0.75', 'h = 0.5', 'Pin 2: Pitolli h = 0.3',
    ]);
    const drawingHeight = Math.round((OUTPUT_SIZE * 2.3) / 3.3);
    expect(Number(attribute(svg, ROOT, 'viewBox').split(' ')[3])).toBeGreaterThan(drawingHeight + 28);
  });

  it('writes the share link, with its fig= and sweep= keys, into the metadata', () => {
    expect(svg).toMatch(/<metadata>[\s\S]*<dc:source>https:\/\/example\.org\/ripplet\/#family=pitolli&amp;h=0\.75&amp;N=2&amp;M=2&amp;fig=pitolli-4&amp;sweep=0\.75,0\.5<\/dc:source>[\s\S]*<\/metadata>/);
  });

  it('draws a limit that is not continuous as dots, unjoined', () => {
    const dots = curveSvgDocument({ points: square, closed: true, curve: new Float64Array([0, 0, 2, 1]), title: 't', unjoined: true });
    const d = pathOf(dots, 'curve');
    expect(d).toMatch(/^M[^ML]+h0M[^ML]+h0$/);
    const back = [...d.matchAll(/M(-?[\d.]+),(-?[\d.]+)h0/g)].map((m) => toDesign(dots)(Number(m[1]), Number(m[2])));
    expect(back[1]![0]).toBeCloseTo(2, 6);
    expect(back[1]![1]).toBeCloseTo(1, 6);
  });
});

describe('drawingBox', () => {
  it('gives a single point a one-unit margin on every side', () => {
    expect(drawingBox([[3, -2]], null)).toEqual({ minX: 2, minY: -3, width: 2, height: 2 });
  });

  it('ignores non-finite curve values and falls back to [−1, 1]² when nothing is finite', () => {
    expect(drawingBox([], new Float64Array([NaN, 1, Infinity, 0]))).toEqual({ minX: -1, minY: -1, width: 2, height: 2 });
  });
});
