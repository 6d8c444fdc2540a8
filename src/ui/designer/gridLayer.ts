import { select } from 'd3-selection';
import type { AppState } from '../../state/types';
import { setAttr } from '../draw/domWrites';
import type { EditorView } from '../editor/editor';
import { toScreen, type ViewTransform } from '../editor/viewTransform';
import type { View } from '../view';
import { gridLabel, gridLines, gridStep } from './grid';
import { diffAttr } from '../draw/selectionWrites';

/** Labels keep this far from the view's edges, in pixels. */
const EDGE = 4;

interface Label {
  readonly key: string;
  readonly text: string;
  readonly x: number;
  readonly y: number;
  readonly anchor: 'start' | 'middle' | 'end';
}

/**
 * A light grid under the drawing, at a spacing that follows the zoom (gridStep), with the axes x = 0 and y = 0
 * drawn darker and the lines labelled along them; an axis out of view has its labels at the nearest edge.
 */
export function createGridLayer(editor: EditorView): View {
  const layer = select(editor.backLayer('grid')).attr('class', 'grid').attr('aria-hidden', 'true');
  const lines = layer.append('path').attr('class', 'grid-lines').node()!;
  const axes = layer.append('path').attr('class', 'grid-axes').node()!;
  const labels = layer.append('g').attr('class', 'grid-labels');
  const svg = (lines.ownerSVGElement ?? lines) as SVGSVGElement;
  let on = false;
  let size: [number, number] = [0, 0];

  function draw(t: ViewTransform): void {
    layer.call(diffAttr, 'display', () => (on ? null : 'none'));
    if (!on) return;
    const [width, height] = size;
    const step = gridStep(t.k);
    setAttr(layer.node()!, 'data-step', String(step));
    const { xs, ys } = gridLines(t, width, height, step);
    const sx = (x: number) => toScreen(t, [x, 0])[0];
    const sy = (y: number) => toScreen(t, [0, y])[1];
    const grid: string[] = [];
    for (const x of xs) if (x !== 0) grid.push(`M${sx(x).toFixed(1)},0V${height}`);
    for (const y of ys) if (y !== 0) grid.push(`M0,${sy(y).toFixed(1)}H${width}`);
    setAttr(lines, 'd', grid.join(''));
    const [ox, oy] = toScreen(t, [0, 0]);
    const axis: string[] = [];
    if (ox >= 0 && ox <= width) axis.push(`M${ox.toFixed(1)},0V${height}`);
    if (oy >= 0 && oy <= height) axis.push(`M0,${oy.toFixed(1)}H${width}`);
    setAttr(axes, 'd', axis.join(''));

    // x labels under the x axis (or along the nearer edge), y labels left of the y axis.
    const labelY = Math.min(Math.max(oy + 14, 14), height - EDGE);
    const labelX = Math.min(Math.max(ox - EDGE, 30), width - EDGE);
    const list: Label[] = [
      ...xs.map((x): Label => ({ key: `x${x}`, text: gridLabel(x, step), x: sx(x) + 3, y: labelY, anchor: 'start' })),
      ...ys.filter((y) => y !== 0).map((y): Label => ({ key: `y${y}`, text: gridLabel(y, step), x: labelX, y: sy(y) - 3, anchor: 'end' })),
    ];
    labels
      .selectAll<SVGTextElement, Label>('text')
      .data(list, (d) => d.key)
      .join('text')
      .attr('x', (d) => d.x.toFixed(1))
      .attr('y', (d) => d.y.toFixed(1))
      .attr('text-anchor', (d) => d.anchor)
      .text((d) => d.text);
  }

  editor.onTransform((t) => {
    if (on) draw(t);
  });
  new ResizeObserver((entries) => {
    const box = entries[entries.length - 1]?.contentRect;
    if (box === undefined) return;
    size = [box.width, box.height];
    if (on) draw(editor.transform());
  }).observe(svg);

  return {
    render(state: AppState) {
      if (state.designer.grid === on) return;
      on = state.designer.grid;
      if (on && size[0] === 0) {
        const box = svg.getBoundingClientRect();
        size = [box.width, box.height];
      }
      draw(editor.transform());
    },
  };
}
