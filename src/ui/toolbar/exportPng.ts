import { cssVariable } from '../theme';
import { standaloneCopy } from './inlineStyles';

/** Where each view is drawn on the composed picture, in CSS pixels. */
interface Placement {
  readonly svg: SVGSVGElement;
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

const GAP = 16;
const SIDE_WIDTH = 480;
/** Device pixels per CSS pixel in the file: sharp on slides, yet a bounded canvas. */
const MAX_SCALE = 2;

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

async function svgImage(svg: SVGSVGElement): Promise<HTMLImageElement> {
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

/** The editor, φ chart and mask chart drawn side by side onto one PNG, on the page's paper colour. */
export async function composeViewsPng(editor: SVGSVGElement, charts: readonly SVGSVGElement[]): Promise<Blob> {
  const doc = editor.ownerDocument;
  const { placements, width, height } = placeViews(editor, charts);
  const scale = Math.min(MAX_SCALE, Math.max(1, doc.defaultView?.devicePixelRatio ?? 1));
  const canvas = doc.createElement('canvas');
  canvas.width = Math.ceil(width * scale);
  canvas.height = Math.ceil(height * scale);
  const context = canvas.getContext('2d');
  if (context === null) throw new Error('this browser cannot draw onto a canvas');
  context.scale(scale, scale);
  context.fillStyle = cssVariable(editor, '--paper');
  context.fillRect(0, 0, width, height);
  const images = await Promise.all(placements.map((p) => svgImage(p.svg)));
  images.forEach((image, i) => {
    const p = placements[i]!;
    if (p.width > 0 && p.height > 0) context.drawImage(image, p.x, p.y, p.width, p.height);
  });
  return new Promise((resolve, reject) => {
    canvas.toBlob((blob) => (blob === null ? reject(new Error('the picture could not be encoded as PNG')) : resolve(blob)), 'image/png');
  });
}
