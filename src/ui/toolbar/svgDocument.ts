import type { Point } from '../../state/types';

/** What an exported vector drawing holds, all in data coordinates. */
export interface CurveDrawing {
  readonly points: readonly Point[];
  readonly closed: boolean;
  /** The limit curve's points, interleaved [x0, y0, …]; null when none was computed. */
  readonly curve: ArrayLike<number> | null;
  readonly title: string;
}

/** The colours of the drawing's parts, as CSS colour strings (the page's light palette: see ui/theme.ts). */
export interface DrawingPalette {
  readonly curve: string;
  readonly control: string;
  readonly paper: string;
}

/** The drawing's longer side in output pixels; strokes are sized against it. */
export const OUTPUT_SIZE = 800;
const MARGIN_SHARE = 0.05;
/** Coordinates are written to this share of the drawing's extent: far below what print can show. */
const RESOLUTION_SHARE = 1e-7;

export interface Box {
  readonly minX: number;
  readonly minY: number;
  readonly width: number;
  readonly height: number;
}

/** Below this extent a drawing counts as a single point: it is far under the 1e-4 grid points are placed on. */
const POINT_EXTENT = 1e-9;

/** The smallest box around the control points and the curve, widened by a 5 % margin (one unit for a single point). */
export function drawingBox(points: readonly Point[], curve: ArrayLike<number> | null): Box {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  const add = (x: number, y: number): void => {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    minX = Math.min(minX, x);
    minY = Math.min(minY, y);
    maxX = Math.max(maxX, x);
    maxY = Math.max(maxY, y);
  };
  for (const [x, y] of points) add(x, y);
  if (curve !== null) for (let i = 0; i + 1 < curve.length; i += 2) add(curve[i]!, curve[i + 1]!);
  if (minX > maxX) return { minX: -1, minY: -1, width: 2, height: 2 };
  const extent = Math.max(maxX - minX, maxY - minY);
  const margin = extent > POINT_EXTENT ? extent * MARGIN_SHARE : 1;
  return { minX: minX - margin, minY: minY - margin, width: maxX - minX + 2 * margin, height: maxY - minY + 2 * margin };
}

/** Writes numbers to a fixed number of decimals, then in their shortest form. */
function numberWriter(box: Box): (x: number) => string {
  const resolution = Math.max(box.width, box.height) * RESOLUTION_SHARE;
  const digits = Math.min(20, Math.max(0, Math.ceil(-Math.log10(resolution))));
  return (x) => {
    const rounded = Number(x.toFixed(digits));
    return String(rounded === 0 ? 0 : rounded);
  };
}

function escapeText(text: string): string {
  return text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}

function pathData(xy: ArrayLike<number>, closed: boolean, write: (x: number) => string): string {
  const parts: string[] = [];
  for (let i = 0; i + 1 < xy.length; i += 2) parts.push(`${i === 0 ? 'M' : 'L'}${write(xy[i]!)},${write(xy[i + 1]!)}`);
  return parts.length > 1 && closed ? `${parts.join('')}Z` : parts.join('');
}

/**
 * A standalone SVG file of the control polygon, its points and the limit curve. The paths keep data
 * coordinates inside a scale(1,-1) group, so that y points up; stroke widths are in data units, sized
 * as if the longer side were 800 px, so the file needs no stylesheet and no non-scaling strokes.
 */
export function curveSvgDocument(drawing: CurveDrawing, palette: DrawingPalette): string {
  const curveColour = escapeText(palette.curve);
  const controlColour = escapeText(palette.control);
  const paperColour = escapeText(palette.paper);
  const box = drawingBox(drawing.points, drawing.curve);
  const write = numberWriter(box);
  const long = Math.max(box.width, box.height);
  const px = long / OUTPUT_SIZE;
  const width = Math.max(1, Math.round((OUTPUT_SIZE * box.width) / long));
  const height = Math.max(1, Math.round((OUTPUT_SIZE * box.height) / long));
  // The group flips y, so the viewBox spans −(top) … −(bottom) on its y axis.
  const viewBox = [box.minX, -(box.minY + box.height), box.width, box.height].map(write).join(' ');
  const polygon = pathData(drawing.points.flat(), drawing.closed, write);
  const curve = drawing.curve === null ? '' : pathData(drawing.curve, drawing.closed, write);
  const dots = drawing.points.map(([x, y]) => `      <circle cx="${write(x)}" cy="${write(y)}" r="${write(4 * px)}"/>`);
  const lines = [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="${viewBox}">`,
    `  <title>${escapeText(drawing.title)}</title>`,
    '  <g transform="scale(1,-1)" fill="none" stroke-linejoin="round" stroke-linecap="round">',
    `    <path class="polygon" d="${polygon}" stroke="${controlColour}" stroke-width="${write(px)}" stroke-dasharray="${write(4 * px)} ${write(3 * px)}"/>`,
  ];
  if (curve !== '') lines.push(`    <path class="curve" d="${curve}" stroke="${curveColour}" stroke-width="${write(2.5 * px)}"/>`);
  lines.push(
    `    <g class="control-points" fill="${paperColour}" stroke="${controlColour}" stroke-width="${write(1.5 * px)}">`,
    ...dots,
    '    </g>',
    '  </g>',
    '</svg>',
    '',
  );
  return lines.join('\n');
}
