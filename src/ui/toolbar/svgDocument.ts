import { t } from '../../i18n/catalog';
import { bezierPathData } from '../exportCurve/svgCurve';
import type { Point } from '../../state/types';
import type { LineStyle, LineWeight } from '../../state/teach/lessons';

/** A reference curve in the drawing: a figure's or sweep's series, or a pin (its number picks its colour). */
export interface DrawnOverlay {
  readonly label: string;
  readonly curve: ArrayLike<number>;
  readonly closed: boolean;
  readonly style: LineStyle;
  readonly weight: LineWeight;
  readonly pin?: number;
}

/** What an exported vector drawing holds, all in data coordinates. */
export interface CurveDrawing {
  readonly points: readonly Point[];
  readonly closed: boolean;
  /** The limit curve's points, interleaved [x0, y0, …]; null when none was computed. */
  readonly curve: ArrayLike<number> | null;
  readonly title: string;
  /** The figure's, the sweep's and the pins' curves, drawn under the live one. */
  readonly overlays?: readonly DrawnOverlay[];
  /** The live curve's legend text, e.g. "limit curve, h = 0.5, N = 2, M = 3". */
  readonly curveLabel?: string;
  /** A limit that is not continuous: its points are drawn as dots, unjoined. */
  readonly unjoined?: boolean;
  /** The scheme and its parameters, written above the drawing. */
  readonly parameters?: string;
  /** The share link that opens this design (and its figure and sweep), written into the file's metadata. */
  readonly link?: string;
  /** The limit curve as cubic Béziers (8 numbers each, design units), drawn instead of its points where given. */
  readonly bezier?: Float64Array | null;
}

/** The colours of the drawing's parts, as CSS colour strings (the page's light palette: see ui/theme.ts). */
export interface DrawingPalette {
  readonly curve: string;
  readonly control: string;
  readonly paper: string;
  readonly ink: string;
  readonly overlay: string;
  /** One colour per pin tone (pins 1, 2, … cycle through them). */
  readonly pins: readonly string[];
}


/** The drawing's longer side in output pixels (CSS px): strokes are sized in px on it. */
export const OUTPUT_SIZE = 800;
const MARGIN_SHARE = 0.05;
/** Coordinates are written to this share of the drawing's extent: far below what print can show. */
const RESOLUTION_SHARE = 1e-7;
/** The header line and the padding around the legend, in output pixels. */
const HEADER = 28;
const PAD = 12;
/** The legend's rows: row height and sample width in output pixels; the width per character of the 13 px text is an estimate. */
const LEGEND = { row: 22, sample: 30, char: 7.2 } as const;

export interface Box {
  readonly minX: number;
  readonly minY: number;
  readonly width: number;
  readonly height: number;
}

/** Below this extent a drawing counts as a single point: it is far under the 1e-4 grid points are placed on. */
const POINT_EXTENT = 1e-9;

/** The smallest box around the control points and the curves, widened by a 5 % margin (one unit for a single point). */
export function drawingBox(points: readonly Point[], curve: ArrayLike<number> | null, more: readonly ArrayLike<number>[] = []): Box {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  const add = (x: number, y: number): void => {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    minX = Math.min(minX, x);
    minY = Math.min(minY, y);
    maxX = Math.max(maxX, x);
    maxY = Math.max(maxY, y);
  };
  for (const [x, y] of points) add(x, y);
  for (const xy of curve === null ? more : [curve, ...more]) for (let i = 0; i + 1 < xy.length; i += 2) add(xy[i]!, xy[i + 1]!);
  if (minX > maxX) return { minX: -1, minY: -1, width: 2, height: 2 };
  const extent = Math.max(maxX - minX, maxY - minY);
  const margin = extent > POINT_EXTENT ? extent * MARGIN_SHARE : 1;
  return { minX: minX - margin, minY: minY - margin, width: maxX - minX + 2 * margin, height: maxY - minY + 2 * margin };
}

/** Writes numbers to a fixed number of decimals, then in their shortest form. */
function numberWriter(resolution: number): (x: number) => string {
  const digits = Math.min(20, Math.max(0, Math.ceil(-Math.log10(resolution))));
  return (x) => {
    const rounded = Number(x.toFixed(digits));
    return String(rounded === 0 ? 0 : rounded);
  };
}

function escapeText(text: string): string {
  return text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}

/** Design x, y to page x, y written, in CSS px with y down. */
type PagePoint = (x: number, y: number) => string;

function pathData(xy: ArrayLike<number>, closed: boolean, point: PagePoint): string {
  const parts: string[] = [];
  for (let i = 0; i + 1 < xy.length; i += 2) parts.push(`${i === 0 ? 'M' : 'L'}${point(xy[i]!, xy[i + 1]!)}`);
  return parts.length > 1 && closed ? `${parts.join('')}Z` : parts.join('');
}

/** The points as dots: zero-length segments drawn round by the line cap. */
function dotsData(xy: ArrayLike<number>, point: PagePoint): string {
  let d = '';
  for (let i = 0; i + 1 < xy.length; i += 2) d += `M${point(xy[i]!, xy[i + 1]!)}h0`;
  return d;
}

/** The stroke of an overlay in output pixels: colour, width and dashes, as the page draws it. */
function overlayStroke(overlay: Pick<DrawnOverlay, 'style' | 'weight' | 'pin'>, palette: DrawingPalette) {
  const colour = overlay.pin === undefined ? palette.overlay : palette.pins[(overlay.pin - 1) % palette.pins.length]!;
  const width = overlay.weight === 'thin' ? 0.8 : overlay.pin === undefined ? 1.6 : 2;
  const dashes = overlay.style === 'dashed' ? [7, 4] : overlay.style === 'dotted' ? [1.5, 3] : null;
  return { colour, width, dashes };
}

interface LegendItem {
  readonly label: string;
  readonly colour: string;
  readonly width: number;
  readonly dashes: readonly number[] | null;
  readonly dots?: boolean;
}

/** The legend's rows under the drawing, left to right, wrapping at the width; returns its SVG and height. */
function legendLines(items: readonly LegendItem[], width: number, top: number, ink: string): { lines: string[]; height: number } {
  let x = PAD;
  let row = 0;
  const lines = ['  <g class="legend" font-family="sans-serif" font-size="13">'];
  for (const item of items) {
    const size = LEGEND.sample + 6 + item.label.length * LEGEND.char;
    if (x > PAD && x + size > width - PAD) {
      x = PAD;
      row++;
    }
    const y = top + LEGEND.row / 2 + row * LEGEND.row;
    const dash = item.dashes === null ? '' : ` stroke-dasharray="${item.dashes.join(' ')}"`;
    const cap = item.dots === true ? ' stroke-linecap="round" stroke-dasharray="0.1 6"' : '';
    lines.push(
      `    <line x1="${x}" y1="${y}" x2="${x + LEGEND.sample}" y2="${y}" stroke="${escapeText(item.colour)}" stroke-width="${item.dots === true ? 5 : item.width}"${dash}${cap}/>`,
      `    <text x="${x + LEGEND.sample + 6}" y="${y + 4.5}" fill="${escapeText(ink)}">${escapeText(item.label)}</text>`,
    );
    x += size + 16;
  }
  lines.push('  </g>');
  return { lines, height: items.length === 0 ? 0 : (row + 1) * LEGEND.row + PAD };
}

/** A drawing laid out flat in page px from (0, 0): its markup, its size, and how to read its polygon back. */
export interface DrawingMarkup {
  readonly lines: readonly string[];
  readonly width: number;
  readonly height: number;
}

/**
 * The design as shown, flat in CSS px with y down, its longer side `size` px: the parameters line, the
 * figure's, sweep's and pins' curves, the control polygon, the limit curve (its cubics where the drawing has
 * them, else its points), the control points and the legend. The polygon carries the page-to-design map
 * (data-to-design, a transform) so that Open SVG file gives the design's own numbers back.
 */
export function drawingMarkup(drawing: CurveDrawing, palette: DrawingPalette, size: number = OUTPUT_SIZE): DrawingMarkup {
  const overlays = drawing.overlays ?? [];
  const box = drawingBox(drawing.points, drawing.curve, overlays.map((o) => o.curve));
  const long = Math.max(box.width, box.height);
  const k = size / long;
  const write = numberWriter(size * RESOLUTION_SHARE);
  const width = Math.max(1, Math.round(k * box.width));
  const height = Math.max(1, Math.round(k * box.height));
  const top = drawing.parameters === undefined ? 0 : HEADER;
  const maxY = box.minY + box.height;
  const point: PagePoint = (x, y) => `${write((x - box.minX) * k)},${write(top + (maxY - y) * k)}`;
  const [curveColour, controlColour, paperColour, inkColour] = [palette.curve, palette.control, palette.paper, palette.ink].map(escapeText);
  const items: LegendItem[] = overlays.length === 0 && drawing.curveLabel === undefined ? [] : [
    { label: drawing.curveLabel ?? 'limit curve', colour: palette.curve, width: 2.5, dashes: null, dots: drawing.unjoined === true },
    { label: t('exportCurve.legend.polygon'), colour: palette.control, width: 1, dashes: [4, 3] },
    ...overlays.map((o) => ({ label: o.label, ...overlayStroke(o, palette) })),
  ];
  const legend = legendLines(items, width, top + height, palette.ink);
  const lines: string[] = [];
  if (drawing.parameters !== undefined) {
    lines.push(`  <text class="parameters" x="${PAD}" y="${HEADER - 9}" font-family="sans-serif" font-size="15" font-weight="600" fill="${inkColour}">${escapeText(drawing.parameters)}</text>`);
  }
  lines.push('  <g class="drawing" fill="none" stroke-linejoin="round" stroke-linecap="round">');
  for (const overlay of overlays) {
    const stroke = overlayStroke(overlay, palette);
    const dash = stroke.dashes === null ? '' : ` stroke-dasharray="${stroke.dashes.join(' ')}"`;
    lines.push(`    <path class="overlay${overlay.pin === undefined ? '' : ' pin'}" data-label="${escapeText(overlay.label)}" d="${pathData(overlay.curve, overlay.closed, point)}" stroke="${escapeText(stroke.colour)}" stroke-width="${stroke.width}"${dash}/>`);
  }
  // Page (u, v) to design: x = minX + u / k, y = maxY + top / k − v / k.
  const toDesign = `matrix(${1 / k} 0 0 ${-1 / k} ${box.minX} ${maxY + top / k})`;
  lines.push(`    <path class="polygon" data-to-design="${toDesign}" d="${pathData(drawing.points.flat(), drawing.closed, point)}" stroke="${controlColour}" stroke-width="1" stroke-dasharray="4 3"/>`);
  const curve = drawing.curve === null ? ''
    : drawing.unjoined === true ? dotsData(drawing.curve, point)
    : drawing.bezier !== undefined && drawing.bezier !== null ? bezierPathData(drawing.bezier, drawing.closed, point)
    : pathData(drawing.curve, drawing.closed, point);
  if (curve !== '') lines.push(`    <path class="curve" d="${curve}" stroke="${curveColour}" stroke-width="${drawing.unjoined === true ? 6 : 2.5}"/>`);
  lines.push(`    <g class="control-points" fill="${paperColour}" stroke="${controlColour}" stroke-width="1.5">`);
  for (const [x, y] of drawing.points) {
    const [cx, cy] = point(x, y).split(',');
    lines.push(`      <circle cx="${cx}" cy="${cy}" r="4"/>`);
  }
  lines.push('    </g>', '  </g>', ...(legend.height > 0 ? legend.lines : []));
  return { lines, width, height: top + height + legend.height };
}

/** The title, description and the share link as RDF metadata: what editors keep and never draw. */
export function metadataLines(title: string, link: string | undefined, parameters?: string): string[] {
  const lines = [`  <title>${escapeText(title)}</title>`];
  if (parameters !== undefined) lines.push(`  <desc>${escapeText(parameters)}</desc>`);
  if (link === undefined) return lines;
  return [
    ...lines,
    '  <metadata>',
    '    <rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#" xmlns:dc="http://purl.org/dc/elements/1.1/">',
    '      <rdf:Description rdf:about="">',
    `        <dc:title>${escapeText(title)}</dc:title>`,
    `        <dc:source>${escapeText(link)}</dc:source>`,
    ...(parameters === undefined ? [] : [`        <dc:description>${escapeText(parameters)}</dc:description>`]),
    '      </rdf:Description>',
    '    </rdf:RDF>',
    '  </metadata>',
  ];
}

/**
 * A standalone SVG file of the design as shown (drawingMarkup): one flat viewBox in CSS px with y down, its
 * width and height in px, strokes in px, and the title and share link in its metadata.
 */
export function curveSvgDocument(drawing: CurveDrawing, palette: DrawingPalette): string {
  const { lines, width, height } = drawingMarkup(drawing, palette);
  return [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" width="${width}px" height="${height}px" viewBox="0 0 ${width} ${height}">`,
    ...metadataLines(drawing.title, drawing.link, drawing.parameters),
    `  <rect class="paper" width="${width}" height="${height}" fill="${escapeText(palette.paper)}"/>`,
    ...lines,
    '</svg>',
    '',
  ].join('\n');
}
