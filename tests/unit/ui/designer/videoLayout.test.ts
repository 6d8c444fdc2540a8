import { describe, expect, it } from 'vitest';
import { videoLayout, type Tile } from '../../../../src/ui/designer/videoLayout';

const area = (tile: Tile) => tile.width * tile.height;
const options = { targetWidth: 1280, titleHeight: 44 };

describe('videoLayout', () => {
  it('gives the editor the whole frame below the title when there are no charts', () => {
    const layout = videoLayout({ width: 640, height: 480 }, [], options);
    expect(layout.width).toBe(1280);
    // 480 · 2 + 44, already even.
    expect(layout.height).toBe(1004);
    expect(layout.editor).toEqual({ x: 0, y: 44, width: 1280, height: 960 });
    expect(layout.charts).toEqual([]);
  });

  it('tiles the editor and the charts with no blank space and keeps each view’s aspect', () => {
    const editor = { width: 700, height: 500 };
    const charts = [
      { width: 400, height: 300 },
      { width: 400, height: 200 },
    ];
    const layout = videoLayout(editor, charts, options);
    expect(layout.width % 2).toBe(0);
    expect(layout.height % 2).toBe(0);
    expect(layout.width).toBeGreaterThanOrEqual(1280);
    const covered = area(layout.title) + area(layout.editor) + layout.charts.reduce((sum, tile) => sum + area(tile), 0);
    expect(covered).toBeCloseTo(layout.width * layout.height, 6);
    // Charts stack in a column right of the editor, from just under the title to the bottom.
    expect(layout.charts[0]!.x).toBe(layout.editor.width);
    expect(layout.charts[0]!.y).toBe(44);
    expect(layout.charts[1]!.y + layout.charts[1]!.height).toBeCloseTo(layout.height, 9);
    // Aspects within the 2 px of rounding to even sizes.
    expect(layout.editor.height / layout.editor.width).toBeCloseTo(500 / 700, 2);
    expect(layout.charts[0]!.height / layout.charts[0]!.width).toBeCloseTo(0.75, 2);
    expect(layout.charts[1]!.height / layout.charts[1]!.width).toBeCloseTo(0.5, 2);
  });

  it('keeps a hidden chart’s place with an empty tile', () => {
    const layout = videoLayout({ width: 600, height: 400 }, [{ width: 0, height: 0 }, { width: 300, height: 300 }], options);
    expect(area(layout.charts[0]!)).toBe(0);
    // One square chart beside a 600 × 400 editor: a 400-wide column, 1000 in all, scaled to 1280.
    expect(layout.charts[1]!.width).toBeCloseTo(layout.charts[1]!.height, 0);
    expect(layout.editor.width + layout.charts[1]!.width).toBe(layout.width);
  });

  it('never shrinks views wider than the target', () => {
    const layout = videoLayout({ width: 1600, height: 900 }, [], options);
    expect(layout.width).toBe(1600);
    expect(layout.height).toBe(944);
  });
});
