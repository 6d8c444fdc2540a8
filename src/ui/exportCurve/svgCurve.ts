import { t } from '../../i18n/catalog';
import type { DrawingPalette } from '../toolbar/svgDocument';
import type { CurveConversion } from './conversion';
import type { CurveExportOptions } from './options';
import { numberWriter, type PageMap } from './pageMap';

/** Stroke widths and the legend's measures, in CSS px. */
const STROKE = { curve: 2, polygon: 1, point: 1.5, radius: 4 } as const;
const LEGEND = { row: 22, sample: 30, pad: 12, font: 13 } as const;

/** Page x, y (CSS px, y down) of design x, y. */
export function toPage(map: PageMap, x: number, y: number): [number, number] {
  return [(x - map.box.minX) * map.pxPerUnit, (map.box.minY + map.box.height - y) * map.pxPerUnit];
}

/** Page numbers to a hundredth of the tolerance (in px), never coarser than a thousandth of a px. */
export function pageWriter(conversion: CurveConversion): (x: number) => string {
  return numberWriter(Math.min(1e-3, (conversion.tolerance * conversion.map.pxPerUnit) / 100));
}

/**
 * A path's d for cubics (8 numbers each, in design units) written through `point`, the design-to-page map: M,
 * then one C per cubic, Z when closed. The one writer of Bézier paths: Export curve and Export SVG use it.
 */
export function bezierPathData(segments: ArrayLike<number>, closed: boolean, point: (x: number, y: number) => string): string {
  if (segments.length === 0) return '';
  const parts = [`M${point(segments[0]!, segments[1]!)}`];
  for (let at = 0; at + 7 < segments.length; at += 8) {
    parts.push(`C${point(segments[at + 2]!, segments[at + 3]!)} ${point(segments[at + 4]!, segments[at + 5]!)} ${point(segments[at + 6]!, segments[at + 7]!)}`);
  }
  if (closed) parts.push('Z');
  return parts.join('');
}

/** The path's d on the page: M, then one C per cubic, Z when closed. */
export function svgPathData(conversion: CurveConversion): string {
  const write = pageWriter(conversion);
  return bezierPathData(conversion.path.segments, conversion.source.closed, (x, y) => toPage(conversion.map, x, y).map(write).join(','));
}

function escapeText(text: string): string {
  return text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}

/**
 * The SVG file: one flat viewBox in CSS px with y down, its width and height in the size's unit, the curve as one
 * path of cubics with its stroke in px; with the figure, the control polygon, its points and a legend under them.
 */
export function curveSvg(conversion: CurveConversion, options: Pick<CurveExportOptions, 'include' | 'sizeUnit'>, palette: DrawingPalette): string {
  const { map, source } = conversion;
  const write = pageWriter(conversion);
  const figure = options.include === 'figure';
  const legendHeight = figure ? 2 * LEGEND.row + LEGEND.pad : 0;
  const width = map.width, height = map.height + legendHeight;
  const inUnit = (px: number): string => (options.sizeUnit === 'mm' ? `${write((px * 25.4) / 96)}mm` : `${write(px)}px`);
  const lines = [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" width="${inUnit(width)}" height="${inUnit(height)}" viewBox="0 0 ${write(width)} ${write(height)}">`,
  ];
  const curveColour = escapeText(palette.curve), controlColour = escapeText(palette.control);
  if (figure) {
    const polygon = source.points.map(([x, y], k) => `${k === 0 ? 'M' : 'L'}${toPage(map, x, y).map(write).join(',')}`).join('') + (source.closed ? 'Z' : '');
    lines.push(`  <path class="polygon" d="${polygon}" fill="none" stroke="${controlColour}" stroke-width="${STROKE.polygon}" stroke-dasharray="4 3"/>`);
  }
  lines.push(`  <path class="curve" d="${svgPathData(conversion)}" fill="none" stroke="${curveColour}" stroke-width="${STROKE.curve}" stroke-linejoin="round" stroke-linecap="round"/>`);
  if (figure) {
    lines.push(`  <g class="control-points" fill="${escapeText(palette.paper)}" stroke="${controlColour}" stroke-width="${STROKE.point}">`);
    for (const [x, y] of source.points) {
      const [px, py] = toPage(map, x, y);
      lines.push(`    <circle cx="${write(px)}" cy="${write(py)}" r="${STROKE.radius}"/>`);
    }
    lines.push('  </g>', `  <g class="legend" font-family="sans-serif" font-size="${LEGEND.font}" fill="${escapeText(palette.ink)}">`);
    const rows: [string, string, number, string][] = [
      [source.label, curveColour, STROKE.curve, ''],
      [t('exportCurve.legend.polygon'), controlColour, STROKE.polygon, ' stroke-dasharray="4 3"'],
    ];
    rows.forEach(([label, colour, strokeWidth, dash], k) => {
      const y = write(map.height + LEGEND.pad / 2 + LEGEND.row * (k + 0.5));
      lines.push(
        `    <line x1="${LEGEND.pad}" y1="${y}" x2="${LEGEND.pad + LEGEND.sample}" y2="${y}" stroke="${colour}" stroke-width="${strokeWidth}"${dash}/>`,
        `    <text x="${LEGEND.pad + LEGEND.sample + 6}" y="${y}" dy="4.5">${escapeText(label)}</text>`,
      );
    });
    lines.push('  </g>');
  }
  lines.push('</svg>', '');
  return lines.join('\n');
}
