import { scriptPieces } from '../format/scripts';

/** Escapes text for an SVG file's text and attribute values. */
export function escapeXml(text: string): string {
  return text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}

/** Width of one character of sans-serif text, as a share of its font size: an estimate, on the wide side. */
const CHAR_SHARE = 0.5;

interface Word {
  readonly pieces: readonly { readonly text: string; readonly position: 'base' | 'sub' | 'sup' }[];
  readonly length: number;
}

/** The caption's words, each with its sub- and superscripts (`γ_{h,2,2}`: γ with h,2,2 below). */
function words(text: string): Word[] {
  const out: { pieces: { text: string; position: 'base' | 'sub' | 'sup' }[]; length: number }[] = [];
  let current: { pieces: { text: string; position: 'base' | 'sub' | 'sup' }[]; length: number } | null = null;
  for (const piece of scriptPieces(text)) {
    const parts = piece.position === 'base' ? piece.text.split(/(\s+)/) : [piece.text];
    for (const part of parts) {
      if (part === '') continue;
      if (piece.position === 'base' && /^\s+$/.test(part)) {
        current = null;
        continue;
      }
      if (current === null) {
        current = { pieces: [], length: 0 };
        out.push(current);
      }
      current.pieces.push({ text: part, position: piece.position });
      current.length += piece.position === 'base' ? part.length : part.length * 0.7;
    }
  }
  return out;
}

/**
 * Lines of SVG text for a caption wrapped at `width` pixels, starting with the baseline at y: sub- and superscripts
 * as shifted tspans. Returns the lines and the height they take.
 */
export function wrappedText(text: string, options: { x: number; y: number; width: number; size: number; weight?: number; fill: string; className: string }): { lines: string[]; height: number } {
  const { x, y, width, size, fill } = options;
  const perLine = Math.max(8, Math.floor(width / (size * CHAR_SHARE)));
  const rows: Word[][] = [[]];
  let used = 0;
  for (const word of words(text)) {
    if (used > 0 && used + 1 + word.length > perLine) {
      rows.push([]);
      used = 0;
    }
    rows[rows.length - 1]!.push(word);
    used += (used > 0 ? 1 : 0) + word.length;
  }
  const lineHeight = Math.round(size * 1.35);
  const weight = options.weight === undefined ? '' : ` font-weight="${options.weight}"`;
  const lines = [`  <text class="${options.className}" font-family="sans-serif" font-size="${size}"${weight} fill="${escapeXml(fill)}">`];
  rows.forEach((row, i) => {
    const spans = row.map((word) =>
      word.pieces
        .map((piece) => (piece.position === 'base' ? escapeXml(piece.text) : `<tspan baseline-shift="${piece.position === 'sub' ? 'sub' : 'super'}" font-size="${Math.round(size * 0.72)}">${escapeXml(piece.text)}</tspan>`))
        .join(''),
    );
    lines.push(`    <tspan x="${x}" y="${y + i * lineHeight}">${spans.join(' ')}</tspan>`);
  });
  lines.push('  </text>');
  return { lines, height: rows.length * lineHeight };
}
