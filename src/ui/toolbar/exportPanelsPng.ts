import { scriptPieces } from '../format/scripts';
import { cssVariable } from '../theme';
import { paperCanvas, svgImage, type LegendSample } from './exportPng';

/** One panel of a side-by-side picture: which side and scheme, its editor, legend, caption and charts. */
export interface PngPanel {
  readonly heading: string;
  readonly editor: SVGSVGElement;
  readonly legend: readonly LegendSample[];
  readonly caption: string | null;
  readonly charts: readonly SVGSVGElement[];
}

const GAP = 16;
const CHART_WIDTH = 480;
const TEXT = { font: '13px sans-serif', bold: '600 14px sans-serif', title: '700 17px sans-serif', line: 18 } as const;
const LEGEND = { row: 20, sample: 28 } as const;

/** The caption as plain text: the papers' sub- and superscript marks dropped, their text kept. */
const plain = (text: string): string => scriptPieces(text).map((piece) => piece.text).join('');

/** The text broken into lines no wider than `width` in the context's font. */
function wrap(context: CanvasRenderingContext2D, text: string, width: number): string[] {
  const lines: string[] = [];
  let line = '';
  for (const word of plain(text).split(/\s+/)) {
    const next = line === '' ? word : `${line} ${word}`;
    if (line !== '' && context.measureText(next).width > width) {
      lines.push(line);
      line = word;
    } else line = next;
  }
  if (line !== '') lines.push(line);
  return lines;
}

/**
 * A side-by-side figure on one white PNG: its title and caption across the top, then each panel in a column:
 * the side and scheme, the editor at its size on screen, its legend, its caption and its charts.
 */
export async function composePanelsPng(panels: readonly PngPanel[], figure: { readonly title: string; readonly caption: string | null }): Promise<Blob> {
  const first = panels[0]!.editor;
  const doc = first.ownerDocument;
  const measure = doc.createElement('canvas').getContext('2d');
  if (measure === null) throw new Error('this browser cannot draw onto a canvas');
  const columns = panels.map((panel) => Math.max(CHART_WIDTH, panel.editor.getBoundingClientRect().width));
  const width = GAP + columns.reduce((sum, w) => sum + w + GAP, 0);
  measure.font = TEXT.title;
  const titleLines = wrap(measure, figure.title, width - 2 * GAP);
  measure.font = TEXT.font;
  const captionLines = figure.caption === null ? [] : wrap(measure, figure.caption, width - 2 * GAP);
  const top = GAP + (titleLines.length + captionLines.length) * TEXT.line + GAP / 2;

  // Each column's blocks, in order, with their heights: measured first, drawn after the images have loaded.
  const layouts = panels.map((panel, i) => {
    const columnWidth = columns[i]!;
    const box = panel.editor.getBoundingClientRect();
    measure.font = TEXT.bold;
    const heading = wrap(measure, panel.heading, columnWidth);
    measure.font = TEXT.font;
    const caption = panel.caption === null ? [] : wrap(measure, panel.caption, columnWidth);
    const charts = panel.charts.map((chart) => {
      const own = chart.getBoundingClientRect();
      return own.width > 0 ? (columnWidth * own.height) / own.width : 0;
    });
    const editorTop = top + heading.length * TEXT.line + 4;
    const legendTop = editorTop + box.height + 6;
    const captionTop = legendTop + panel.legend.length * LEGEND.row + 6;
    const chartsTop = captionTop + caption.length * TEXT.line + GAP / 2;
    const bottom = chartsTop + charts.reduce((sum, h) => sum + h + GAP / 2, 0);
    return { heading, caption, charts, box, editorTop, legendTop, captionTop, chartsTop, bottom };
  });
  const height = Math.ceil(Math.max(...layouts.map((l) => l.bottom)) + GAP);

  const { canvas, context } = paperCanvas(first, width, height);
  const ink = cssVariable(first, '--ink');
  const images = await Promise.all(panels.map(async (panel) => ({
    editor: await svgImage(panel.editor),
    legend: await Promise.all(panel.legend.map((entry) => svgImage(entry.sample))),
    charts: await Promise.all(panel.charts.map((chart) => svgImage(chart))),
  })));
  context.fillStyle = ink;
  context.textBaseline = 'top';
  context.font = TEXT.title;
  titleLines.forEach((line, k) => context.fillText(line, GAP, GAP + k * TEXT.line));
  context.font = TEXT.font;
  captionLines.forEach((line, k) => context.fillText(line, GAP, GAP + (titleLines.length + k) * TEXT.line));
  let x = GAP;
  panels.forEach((panel, i) => {
    const layout = layouts[i]!;
    const drawn = images[i]!;
    context.fillStyle = ink;
    context.font = TEXT.bold;
    layout.heading.forEach((line, k) => context.fillText(line, x, top + k * TEXT.line));
    if (layout.box.width > 0 && layout.box.height > 0) context.drawImage(drawn.editor, x, layout.editorTop, layout.box.width, layout.box.height);
    context.font = TEXT.font;
    context.textBaseline = 'middle';
    panel.legend.forEach((entry, k) => {
      const y = layout.legendTop + k * LEGEND.row;
      context.drawImage(drawn.legend[k]!, x, y + 4, LEGEND.sample, 10);
      context.fillText(entry.label, x + LEGEND.sample + 8, y + 9);
    });
    context.textBaseline = 'top';
    layout.caption.forEach((line, k) => context.fillText(line, x, layout.captionTop + k * TEXT.line));
    let y = layout.chartsTop;
    layout.charts.forEach((chartHeight, k) => {
      if (chartHeight > 0) context.drawImage(drawn.charts[k]!, x, y, columns[i]!, chartHeight);
      y += chartHeight + GAP / 2;
    });
    x += columns[i]! + GAP;
  });
  return new Promise((resolve, reject) => {
    canvas.toBlob((blob) => (blob === null ? reject(new Error('the picture could not be encoded as PNG')) : resolve(blob)), 'image/png');
  });
}
