/** A view's place in a video frame, in frame pixels. */
export interface Tile {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

export interface VideoLayout {
  readonly width: number;
  readonly height: number;
  /** The title line across the top. */
  readonly title: Tile;
  readonly editor: Tile;
  readonly charts: readonly Tile[];
}

/** Even sizes: VP8 and VP9 encode whole 2 × 2 blocks. */
const even = (value: number) => 2 * Math.ceil(value / 2);

/**
 * The frame of a recording: a title line, then the editor at its own aspect filling the rest, and the charts,
 * if any, stacked in a column at the editor's right whose width makes their heights add up to the editor's
 * exactly, so that no part of the frame is left blank. Sizes are scaled so that the frame is `targetWidth`
 * wide (never below the views' own size); `editor` and `charts` are the views' sizes on screen.
 */
export function videoLayout(editor: { readonly width: number; readonly height: number }, charts: readonly { readonly width: number; readonly height: number }[], options: { readonly targetWidth: number; readonly titleHeight: number }): VideoLayout {
  // A chart with no size (hidden) gets an empty tile, so that tiles stay in the charts' order.
  const aspects = charts.map((c) => (c.width > 0 && c.height > 0 ? c.height / c.width : 0));
  const sum = aspects.reduce((total, a) => total + a, 0);
  const editorHeight = Math.max(1, editor.height);
  const editorWidth = Math.max(1, editor.width);
  // A column of width w holds charts of heights w·a_i: it is the editor's height when w = H / Σ a_i.
  const column = sum === 0 ? 0 : editorHeight / sum;
  const natural = editorWidth + column;
  const scale = Math.max(1, options.targetWidth / natural);
  const width = even(natural * scale);
  const titleHeight = options.titleHeight;
  const height = even(titleHeight + editorHeight * scale);
  const body = height - titleHeight;
  // The rounding to even sizes is shared out so that the tiles cover the frame exactly.
  const left = sum === 0 ? width : Math.round(editorWidth * scale);
  const editorTile: Tile = { x: 0, y: titleHeight, width: left, height: body };
  const chartTiles: Tile[] = [];
  let y = titleHeight;
  for (const a of aspects) {
    const tileHeight = sum === 0 ? 0 : (body * a) / sum;
    chartTiles.push({ x: left, y, width: a === 0 ? 0 : width - left, height: tileHeight });
    y += tileHeight;
  }
  return { width, height, title: { x: 0, y: 0, width, height: titleHeight }, editor: editorTile, charts: chartTiles };
}
