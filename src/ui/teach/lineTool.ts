import { pointer, select } from 'd3-selection';
import type { AppState, Point } from '../../state/types';
import type { LineEnd, LineEnds } from '../../state/teach/shape';
import { toData, toScreen, type ViewTransform } from '../editor/viewTransform';
import type { TeachContext } from './context';
import { diffAttr } from '../draw/selectionWrites';
import { claimTouch } from '../touchClaim';
import { lineKeyStep } from './lineKeys';
import { t } from '../../i18n/catalog';

/** How far past its ends the whole line is drawn, in screen pixels: beyond any screen. */
const REACH = 1e5;
const END_RADIUS = 6;
const HIT_RADIUS = 14;

export interface LineToolOverlay {
  render(state: AppState): void;
}

/**
 * The line tool on the editor: while on, a drag on the background draws a line (kept in data
 * coordinates in the shape slice), its two ends can be dragged, and Escape cancels the drag.
 * The segment is drawn solid and the rest of the whole line dashed, since the counts are for the whole line.
 */
export function createLineTool(context: TeachContext): LineToolOverlay {
  const { editor, dispatch } = context;
  const layerNode = editor.screenLayer('line');
  const svgNode = layerNode.ownerSVGElement!;
  const layer = select(layerNode).attr('class', 'line-tool');
  const whole = layer.append('line').attr('class', 'line-whole');
  const segment = layer.append('line').attr('class', 'line-segment');
  const ends = (['from', 'to'] as const).map((end) => {
    const g = layer.append('g').attr('class', 'line-end').attr('data-end', end).attr('aria-label', end === 'from' ? t('teach.lineTool.lineStart') : t('teach.lineTool.lineEnd'))
      .attr('role', 'button').attr('tabindex', 0);
    g.append('circle').attr('class', 'hit').attr('r', HIT_RADIUS);
    g.append('circle').attr('class', 'dot').attr('r', END_RADIUS);
    return g;
  });
  let shown: LineEnds | null = null;
  let activePointer: number | null = null;

  const dataPoint = (event: PointerEvent): Point => {
    const [x, y] = pointer(event, svgNode);
    return toData(editor.transform(), [x, y]);
  };

  function draw(t: ViewTransform): void {
    layer.call(diffAttr, 'display', () => (shown === null ? 'none' : null));
    if (shown === null) return;
    const [ax, ay] = toScreen(t, shown.from);
    const [bx, by] = toScreen(t, shown.to);
    const length = Math.hypot(bx - ax, by - ay) || 1;
    const ux = (bx - ax) / length, uy = (by - ay) / length;
    whole.attr('x1', ax - REACH * ux).attr('y1', ay - REACH * uy).attr('x2', bx + REACH * ux).attr('y2', by + REACH * uy);
    segment.attr('x1', ax).attr('y1', ay).attr('x2', bx).attr('y2', by);
    ends[0]!.attr('transform', `translate(${ax},${ay})`);
    ends[1]!.attr('transform', `translate(${bx},${by})`);
  }

  function release(): void {
    if (activePointer !== null && svgNode.hasPointerCapture(activePointer)) svgNode.releasePointerCapture(activePointer);
    activePointer = null;
  }

  // While the tool is on, one finger draws the line rather than scrolling the page.
  claimTouch(svgNode, () => context.getState().teach.shape.lineTool);
  svgNode.addEventListener('pointerdown', (event) => {
    const state = context.getState().teach.shape;
    if (!state.lineTool || event.button !== 0 || activePointer !== null || !(event.target instanceof Element)) return;
    const end = event.target.closest('.line-end')?.getAttribute('data-end') as LineEnd | null | undefined;
    // Control points keep their own drag tool while the line tool is on.
    if (!end && event.target.closest('.handle')) return;
    event.preventDefault();
    activePointer = event.pointerId;
    svgNode.setPointerCapture(event.pointerId);
    dispatch(end ? { type: 'shape/lineGrab', end } : { type: 'shape/lineStart', at: dataPoint(event) }, event);
  });
  svgNode.addEventListener('pointermove', (event) => {
    if (event.pointerId === activePointer) dispatch({ type: 'shape/lineMove', to: dataPoint(event) }, event);
  });
  for (const type of ['pointerup', 'pointercancel'] as const) {
    svgNode.addEventListener(type, (event) => {
      if (event.pointerId !== activePointer) return;
      release();
      dispatch({ type: 'shape/lineCommit' }, event);
    });
  }
  svgNode.ownerDocument.addEventListener('keydown', (event) => {
    if (event.key !== 'Escape' || activePointer === null) return;
    event.preventDefault();
    release();
    dispatch({ type: 'shape/lineCancel' }, event);
  });
  // An end moves with the arrows, as a control point does: one grab, one move and one commit per key.
  layerNode.addEventListener('keydown', (event) => {
    const end = (event.target as Element).closest('.line-end')?.getAttribute('data-end') as LineEnd | null | undefined;
    const line = context.getState().teach.shape.line;
    const step = lineKeyStep(event, editor.transform().k);
    if (!end || line === null || step === null || activePointer !== null) return;
    event.preventDefault();
    event.stopPropagation();
    const at = line[end];
    dispatch({ type: 'shape/lineGrab', end }, event);
    dispatch({ type: 'shape/lineMove', to: [at[0] + step[0], at[1] + step[1]] }, event);
    dispatch({ type: 'shape/lineCommit' }, event);
  });
  editor.onTransform(draw);
  // Drawn now too: the panel may be built after the editor's first fit.
  draw(editor.transform());

  return {
    render(state) {
      const { lineTool, line } = state.teach.shape;
      editor.setBackgroundPan(!lineTool);
      svgNode.classList.toggle('line-tool-on', lineTool);
      const next = lineTool ? line : null;
      if (next !== shown) {
        shown = next;
        draw(editor.transform());
      }
    },
  };
}
