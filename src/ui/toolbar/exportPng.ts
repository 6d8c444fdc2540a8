import { cssVariable } from '../theme';
import { standaloneCopy } from './inlineStyles';

/** Where each view is drawn on the composed picture: a rectangle in CSS pixels. */
interface Placement extends Pick<DOMRectReadOnly, 'x' | 'y' | 'width' | 'height'> {
  readonly svg: SVGSVGElement;
}

const GAP = 16;
const SIDE_WIDTH = 480;
/** Device pixels per CSS pixel in the file: at least 2, sharp on slides and in print, yet a bounded canvas. */
const SCALE = { min: 2, max: 3 } as const;
/** The editor legend's rows under the editor: row height and sample width in CSS pixels, and the labels' font. */
const LEGEND = { row: 20, sample: 28, font: '13px sans-serif' } as const;

/** One entry of the editor's legend: the small SVG sample of its line, and its text. */
export interface LegendSample {
  readonly sample: SVGSVGElement;
  readonly label: string;
}

/** Device pixels per CSS pixel for the picture: the screen's ratio, but never below 2 nor above 3. */
export function exportScale(devicePixelRatio: number): number {
  return Math.min(SCALE.max, Math.max(SCALE.min, Number.isFinite(devicePixelRatio) ? devicePixelRatio : 1));
}

/** The editor on the left at its on-screen size, the charts stacked to its right at a common width. */
export function placeViews(editor: SVGSVGElement, charts: readonly SVGSVGElement[]): { placements: Placement[]; width: number; height: number } {
  const box = editor.getBoundingClientRect();
  const placements: Placement[] = [{ svg: editor, x: GAP, y: GAP, width: box.width, height: box.height }];
  let y = GAP;
  const x = GAP + box.width + GAP;
  for (const chart of charts) {
    const own = chart.getBoundingClientRect();
    const height = own.width > 0 ? (SIDE_WIDTH * own.height) / own.width : 0;
    placements.push({ svg: chart, x, y, width: SIDE_WIDTH, height });
    y += height + GAP;
  }
  return { placements, width: x + SIDE_WIDTH + GAP, height: Math.max(GAP + box.height + GAP, y) };
}

/** The SVG drawn as an image, through a standalone copy with its computed styles. */
export async function svgImage(svg: SVGSVGElement): Promise<HTMLImageElement> {
  const text = new XMLSerializer().serializeToString(standaloneCopy(svg));
  const url = URL.createObjectURL(new Blob([text], { type: 'image/svg+xml' }));
  try {
    const image = new Image();
    image.src = url;
    await image.decode();
    return image;
  } finally {
    URL.revokeObjectURL(url);
  }
}

/** A canvas of width × height CSS pixels at the export's scale, filled with the paper colour of `view`'s page. */
export function paperCanvas(view: Element, width: number, height: number): { canvas: HTMLCanvasElement; context: CanvasRenderingContext2D } {
  const doc = view.ownerDocument;
  const scale = exportScale(doc.defaultView?.devicePixelRatio ?? 1);
  const canvas = doc.createElement('canvas');
  canvas.width = Math.ceil(width * scale);
  canvas.height = Math.ceil(height * scale);
  const context = canvas.getContext('2d');
  if (context === null) throw new Error('this browser cannot draw onto a canvas');
  context.scale(scale, scale);
  context.fillStyle = cssVariable(view, '--paper');
  context.fillRect(0, 0, width, height);
  return { canvas, context };
}

/**
 * The editor, φ chart and mask chart drawn side by side onto one white PNG at twice the CSS size or more, with the
 * editor's legend in rows under the editor.
 */
export async function composeViewsPng(editor: SVGSVGElement, charts: readonly SVGSVGElement[], legend: readonly LegendSample[] = []): Promise<Blob> {
  const placed = placeViews(editor, charts);
  const editorBox = placed.placements[0]!;
  const legendTop = editorBox.y + editorBox.height + 8;
  const legendHeight = legend.length * LEGEND.row;
  const width = placed.width;
  const height = Math.max(placed.height, legendTop + legendHeight + GAP);
  const { canvas, context } = paperCanvas(editor, width, height);
  const images = await Promise.all(placed.placements.map((p) => svgImage(p.svg)));
  images.forEach((image, i) => {
    const p = placed.placements[i]!;
    if (p.width > 0 && p.height > 0) context.drawImage(image, p.x, p.y, p.width, p.height);
  });
  const samples = await Promise.all(legend.map((entry) => svgImage(entry.sample)));
  context.font = LEGEND.font;
  context.textBaseline = 'middle';
  context.fillStyle = cssVariable(editor, '--ink');
  legend.forEach((entry, i) => {
    const y = legendTop + i * LEGEND.row;
    context.drawImage(samples[i]!, editorBox.x, y + 4, LEGEND.sample, 10);
    context.fillText(entry.label, editorBox.x + LEGEND.sample + 8, y + 9);
  });
  return new Promise((resolve, reject) => {
    canvas.toBlob((blob) => (blob === null ? reject(new Error('the picture could not be encoded as PNG')) : resolve(blob)), 'image/png');
  });
}
