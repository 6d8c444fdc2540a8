import { curveSvgDocument, type CurveDrawing, type DrawingPalette } from './svgDocument';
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

/** A standalone SVG document (or chart copy) nested at (x, y), scaled to `width`; returns its markup and height. */
function nested(markup: string, x: number, y: number, width: number, own: { width: number; height: number }): { line: string; height: number } {
  const body = markup.replace(/^<\?xml[^>]*>\s*/, '');
  const height = own.width > 0 ? (width * own.height) / own.width : 0;
  const open = body.match(/^<svg\b[^>]*>/)?.[0] ?? '<svg>';
  const viewBox = open.match(/\bviewBox="([^"]*)"/)?.[1] ?? `0 0 ${own.width} ${own.height}`;
  const attrs = open
    .replace(/\s(width|height|x|y|viewBox|xmlns)="[^"]*"/g, '')
    .replace(/^<svg/, `<svg x="${x}" y="${y}" width="${width}" height="${height.toFixed(1)}" viewBox="${viewBox}"`);
  return { line: attrs + body.slice(open.length), height };
}

const sizeOf = (document: string): { width: number; height: number } => ({
  width: Number(document.match(/<svg\b[^>]*\bwidth="([\d.]+)"/)?.[1] ?? PANEL_WIDTH),
  height: Number(document.match(/<svg\b[^>]*\bheight="([\d.]+)"/)?.[1] ?? PANEL_WIDTH),
});

/**
 * One SVG file of a side-by-side figure: its title and caption across the top, then each panel in a column of its
 * own, left to right: which side and scheme, its drawing (curve, overlays and legend, as Export SVG draws one
 * design), its caption, and its charts under it. The share link goes into the file's metadata.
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
    const document = curveSvgDocument(panel.drawing, palette);
    const drawing = nested(document, x, y, PANEL_WIDTH, sizeOf(document));
    body.push(`  ${drawing.line.replace(/^<svg /, '<svg class="panel-drawing" ')}`);
    y += drawing.height + 8;
    if (panel.caption !== null) {
      const caption = wrappedText(panel.caption, { x, y: y + 12, width: PANEL_WIDTH, size: 13, fill: palette.ink, className: 'panel-caption' });
      body.push(...caption.lines);
      y += caption.height + 12;
    }
    for (const chart of panel.charts) {
      const placed = nested(chart.markup, x, y, PANEL_WIDTH, chart);
      body.push(`  ${placed.line.replace(/^<svg /, '<svg class="panel-chart" ')}`);
      y += placed.height + 8;
    }
    body.push('  </g>');
    bottom = Math.max(bottom, y);
  });
  const height = Math.ceil(bottom + PAD);
  return [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}">`,
    `  <title>${escapeXml(figure.title)}</title>`,
    '  <metadata>',
    '    <rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#" xmlns:dc="http://purl.org/dc/elements/1.1/">',
    `      <rdf:Description rdf:about=""><dc:title>${escapeXml(figure.title)}</dc:title><dc:source>${escapeXml(figure.link)}</dc:source></rdf:Description>`,
    '    </rdf:RDF>',
    '  </metadata>',
    `  <rect class="paper" width="${width}" height="${height}" fill="${escapeXml(palette.paper)}"/>`,
    ...body,
    '</svg>',
    '',
  ].join('\n');
}
