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


/** The drawing's longer side in output pixels; strokes are sized against it. */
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

/** The points as dots: zero-length segments drawn round by the line cap. */
function dotsData(xy: ArrayLike<number>, write: (x: number) => string): string {
  let d = '';
  for (let i = 0; i + 1 < xy.length; i += 2) d += `M${write(xy[i]!)},${write(xy[i + 1]!)}h0`;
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

/**
 * A standalone SVG file of the design as shown: the control polygon and its points, the limit curve, the figure's,
 * sweep's and pins' curves, a legend and the parameters, and the share link in its metadata. The data sit in a
 * nested <svg> whose viewBox is in data coordinates, inside a scale(1,-1) group so that y points up; its stroke
 * widths are in data units, sized as if the longer side were 800 px, so the file needs no stylesheet.
 */
export function curveSvgDocument(drawing: CurveDrawing, palette: DrawingPalette): string {
  const overlays = drawing.overlays ?? [];
  const box = drawingBox(drawing.points, drawing.curve, overlays.map((o) => o.curve));
  const write = numberWriter(box);
  const long = Math.max(box.width, box.height);
  const px = long / OUTPUT_SIZE;
  const width = Math.max(1, Math.round((OUTPUT_SIZE * box.width) / long));
  const height = Math.max(1, Math.round((OUTPUT_SIZE * box.height) / long));
  const [curveColour, controlColour, paperColour, inkColour] = [palette.curve, palette.control, palette.paper, palette.ink].map(escapeText);
  const header = drawing.parameters === undefined ? 0 : HEADER;
  const items: LegendItem[] = overlays.length === 0 && drawing.curveLabel === undefined ? [] : [
    { label: drawing.curveLabel ?? 'limit curve', colour: palette.curve, width: 2.5, dashes: null, dots: drawing.unjoined === true },
    { label: 'control polygon', colour: palette.control, width: 1, dashes: [4, 3] },
    ...overlays.map((o) => ({ label: o.label, ...overlayStroke(o, palette) })),
  ];
  const legend = legendLines(items, width, header + height, palette.ink);
  const total = header + height + legend.height;
  // The group flips y, so the viewBox spans −(top) … −(bottom) on its y axis.
  const viewBox = [box.minX, -(box.minY + box.height), box.width, box.height].map(write).join(' ');
  const polygon = pathData(drawing.points.flat(), drawing.closed, write);
  const curve = drawing.curve === null ? '' : drawing.unjoined === true ? dotsData(drawing.curve, write) : pathData(drawing.curve, drawing.closed, write);
  const dots = drawing.points.map(([x, y]) => `        <circle cx="${write(x)}" cy="${write(y)}" r="${write(4 * px)}"/>`);
  const lines = [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${total}" viewBox="0 0 ${width} ${total}">`,
    `  <title>${escapeText(drawing.title)}</title>`,
  ];
  if (drawing.parameters !== undefined) lines.push(`  <desc>${escapeText(drawing.parameters)}</desc>`);
  if (drawing.link !== undefined) {
    lines.push(
      '  <metadata>',
      '    <rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#" xmlns:dc="http://purl.org/dc/elements/1.1/">',
      '      <rdf:Description rdf:about="">',
      `        <dc:title>${escapeText(drawing.title)}</dc:title>`,
      `        <dc:source>${escapeText(drawing.link)}</dc:source>`,
      ...(drawing.parameters === undefined ? [] : [`        <dc:description>${escapeText(drawing.parameters)}</dc:description>`]),
      '      </rdf:Description>',
      '    </rdf:RDF>',
      '  </metadata>',
    );
  }
  lines.push(`  <rect class="paper" width="${width}" height="${total}" fill="${paperColour}"/>`);
  if (drawing.parameters !== undefined) {
    lines.push(`  <text class="parameters" x="${PAD}" y="${HEADER - 9}" font-family="sans-serif" font-size="15" font-weight="600" fill="${inkColour}">${escapeText(drawing.parameters)}</text>`);
  }
  lines.push(
    `  <svg class="drawing" y="${header}" width="${width}" height="${height}" viewBox="${viewBox}">`,
    '    <g transform="scale(1,-1)" fill="none" stroke-linejoin="round" stroke-linecap="round">',
  );
  for (const overlay of overlays) {
    const stroke = overlayStroke(overlay, palette);
    const dash = stroke.dashes === null ? '' : ` stroke-dasharray="${stroke.dashes.map((d) => write(d * px)).join(' ')}"`;
    const name = escapeText(overlay.label);
    lines.push(`      <path class="overlay${overlay.pin === undefined ? '' : ' pin'}" data-label="${name}" d="${pathData(overlay.curve, overlay.closed, write)}" stroke="${escapeText(stroke.colour)}" stroke-width="${write(stroke.width * px)}"${dash}/>`);
  }
  lines.push(`      <path class="polygon" d="${polygon}" stroke="${controlColour}" stroke-width="${write(px)}" stroke-dasharray="${write(4 * px)} ${write(3 * px)}"/>`);
  if (curve !== '') lines.push(`      <path class="curve" d="${curve}" stroke="${curveColour}" stroke-width="${write((drawing.unjoined === true ? 6 : 2.5) * px)}"/>`);
  lines.push(
    `      <g class="control-points" fill="${paperColour}" stroke="${controlColour}" stroke-width="${write(1.5 * px)}">`,
    ...dots,
    '      </g>',
    '    </g>',
    '  </svg>',
    ...(legend.height > 0 ? legend.lines : []),
    '</svg>',
    '',
  );
  return lines.join('\n');
}
