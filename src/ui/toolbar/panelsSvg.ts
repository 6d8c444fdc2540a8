import { drawingMarkup, metadataLines, type CurveDrawing, type DrawingPalette } from './svgDocument';
import { escapeXml, wrappedText } from './svgText';

/** A chart as standalone SVG markup (a copy with its styles inlined) and its size on screen. */
export interface ChartMarkup {
  readonly markup: string;
  readonly width: number;
  readonly height: number;
}

/** One panel of a side-by-side figure: which side and scheme, its drawing, its caption and its charts. */
export interface SvgPanel {
  readonly heading: string;
  readonly drawing: CurveDrawing;
  readonly caption: string | null;
  readonly charts: readonly ChartMarkup[];
}

const PANEL_WIDTH = 560;
const PAD = 16;
const GAP = 24;

/**
 * A standalone chart's markup drawn flat at (x, y), scaled to `width`: its content in a group that maps its
 * viewBox there, so that the file holds no nested <svg>. Returns the group and its height.
 */
function flatChart(markup: string, x: number, y: number, width: number, own: { width: number; height: number }): { lines: string[]; height: number } {
  const body = markup.replace(/^<\?xml[^>]*>\s*/, '').trim();
  const open = body.match(/^<svg\b[^>]*>/)?.[0] ?? '';
  const inner = body.slice(open.length).replace(/<\/svg>\s*$/, '');
  const [vx, vy, vw, vh] = (open.match(/\bviewBox="([^"]*)"/)?.[1] ?? `0 0 ${own.width} ${own.height}`).trim().split(/[\s,]+/).map(Number);
  const viewWidth = vw! > 0 ? vw! : own.width;
  const viewHeight = vh! > 0 ? vh! : own.height;
  const scale = viewWidth > 0 ? width / viewWidth : 1;
  const height = scale * viewHeight;
  const transform = `translate(${x} ${y.toFixed(1)}) scale(${Number(scale.toPrecision(6))}) translate(${-(vx ?? 0)} ${-(vy ?? 0)})`;
  // The chart's own attributes (its name, its inlined style) move to the group; its viewport's do not.
  const kept = open.replace(/^<svg|>$/g, '').replace(/\s(width|height|x|y|viewBox|xmlns|class|preserveAspectRatio)="[^"]*"/g, '').replace(/\/$/, '').trim();
  return { lines: [`  <g class="panel-chart"${kept === '' ? '' : ` ${kept}`} transform="${transform}">`, inner, '  </g>'], height };
}

/**
 * One SVG file of a side-by-side figure: its title and caption across the top, then each panel in a column of its
 * own, left to right: which side and scheme, its drawing (curve, overlays and legend, as Export SVG draws one
 * design, in a translated group: nothing nested), its caption, and its charts under it. The share link goes into the file's metadata.
 */
export function panelsSvgDocument(panels: readonly SvgPanel[], figure: { readonly title: string; readonly caption: string | null; readonly link: string }, palette: DrawingPalette): string {
  const width = PAD * 2 + panels.length * PANEL_WIDTH + (panels.length - 1) * GAP;
  const body: string[] = [];
  let top = PAD + 16;
  const title = wrappedText(figure.title, { x: PAD, y: top, width: width - 2 * PAD, size: 17, weight: 700, fill: palette.ink, className: 'figure-title' });
  body.push(...title.lines);
  top += title.height;
  if (figure.caption !== null) {
    const caption = wrappedText(figure.caption, { x: PAD, y: top + 4, width: width - 2 * PAD, size: 13, fill: palette.ink, className: 'figure-caption' });
    body.push(...caption.lines);
    top += caption.height + 4;
  }
  top += 8;
  let bottom = top;
  panels.forEach((panel, i) => {
    const x = PAD + i * (PANEL_WIDTH + GAP);
    body.push(`  <g class="panel" data-panel="${i}">`);
    const heading = wrappedText(panel.heading, { x, y: top + 14, width: PANEL_WIDTH, size: 14, weight: 600, fill: palette.ink, className: 'panel-heading' });
    body.push(...heading.lines);
    let y = top + heading.height + 6;
    const drawing = drawingMarkup(panel.drawing, palette, PANEL_WIDTH);
    body.push(`  <g class="panel-drawing" transform="translate(${x} ${y})">`, ...drawing.lines, '  </g>');
    y += drawing.height + 8;
    if (panel.caption !== null) {
      const caption = wrappedText(panel.caption, { x, y: y + 12, width: PANEL_WIDTH, size: 13, fill: palette.ink, className: 'panel-caption' });
      body.push(...caption.lines);
      y += caption.height + 12;
    }
    for (const chart of panel.charts) {
      const placed = flatChart(chart.markup, x, y, PANEL_WIDTH, chart);
      body.push(...placed.lines);
      y += placed.height + 8;
    }
    body.push('  </g>');
    bottom = Math.max(bottom, y);
  });
  const height = Math.ceil(bottom + PAD);
  return [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" width="${width}px" height="${height}px" viewBox="0 0 ${width} ${height}">`,
    ...metadataLines(figure.title, figure.link),
    `  <rect class="paper" width="${width}" height="${height}" fill="${escapeXml(palette.paper)}"/>`,
    ...body,
    '</svg>',
    '',
  ].join('\n');
}
