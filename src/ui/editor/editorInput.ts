import { pointer } from 'd3-selection';
import type { Action, AppState, Point } from '../../state/types';
import type { Dispatch } from '../view';
import { claimTouch } from '../touchClaim';
import { dragTransition, IDLE, type DragState, type ToolEvent } from './dragTool';
import type { PointSnap } from './editorView';
import { insertionIndex } from './geometry';
import { handleIndex, handleOf } from './handles';
import { insertKeyAction } from './insertKey';
import { pointKeyAction } from './keyboard';
import { toData, type ViewTransform } from './viewTransform';

export interface EditorInputOptions {
  readonly svg: SVGSVGElement;
  readonly container: HTMLElement;
  readonly dispatch: Dispatch;
  /** The store's state now (see EditorOptions.getState), or null before the first render. */
  readonly current: () => AppState | null;
  readonly transform: () => ViewTransform;
  /** Where dragged and inserted points land now. */
  readonly snap: () => PointSnap;
  /** Asks for the handle of point `index` to take the focus once it is drawn. */
  readonly focusWhenDrawn: (index: number) => void;
}

/**
 * The editor's input: a handle dragged with the pointer (the drag tool's transitions), Escape to put it back,
 * keys on the focused or selected handle, focus selecting a handle, and a double click inserting a point.
 */
export function attachEditorInput(options: EditorInputOptions): void {
  const { svg: svgNode, container, dispatch, current } = options;
  let tool: DragState = IDLE;
  const snapped = (action: Action, source: Event): Action =>
    action.type === 'design/movePoint' || action.type === 'design/insertPoint' ? { ...action, point: options.snap()(action.point, source) } : action;
  const controlPoint = (index: number): Point | undefined => current()?.design.points[index];
  const screenAndData = (event: PointerEvent | MouseEvent): { screen: Point; data: Point } => {
    const screen = pointer(event, svgNode) as [number, number];
    return { screen, data: toData(options.transform(), screen) };
  };
  // The new tool state is in place before dispatching, in case a dispatch renders synchronously.
  const step = (event: ToolEvent, source: Event): void => {
    const result = dragTransition(tool, event);
    tool = result.state;
    for (const action of result.actions) dispatch(snapped(action, source), source);
  };

  claimTouch(svgNode, (target) => handleOf(target) !== null, (event) => {
    if (tool.phase !== 'idle') step({ type: 'escape' }, event); // Now a pinch (viewport.ts): the point goes back.
  });
  svgNode.addEventListener('pointerdown', (event) => {
    const handle = handleOf(event.target);
    if (handle === null || event.button !== 0) return;
    const index = handleIndex(handle);
    const anchor = controlPoint(index);
    if (anchor === undefined) return;
    event.preventDefault();
    svgNode.setPointerCapture(event.pointerId);
    step({ type: 'down', pointerId: event.pointerId, index, anchor, ...screenAndData(event) }, event);
    handle.focus({ preventScroll: true });
  });
  svgNode.addEventListener('pointermove', (event) => {
    if (tool.phase === 'idle') return;
    step({ type: 'move', pointerId: event.pointerId, ...screenAndData(event) }, event);
  });
  svgNode.addEventListener('pointerup', (event) => {
    step({ type: 'up', pointerId: event.pointerId }, event);
    if (svgNode.hasPointerCapture(event.pointerId)) svgNode.releasePointerCapture(event.pointerId);
  });
  // A cancelled pointer (the browser took the touch) keeps what was dragged, like a lost capture.
  for (const type of ['pointercancel', 'lostpointercapture'] as const) {
    svgNode.addEventListener(type, (event) => step({ type: 'lostCapture', pointerId: event.pointerId }, event));
  }
  container.ownerDocument.addEventListener('keydown', (event) => {
    if (event.key !== 'Escape' || tool.phase === 'idle') return;
    const { pointerId } = tool;
    step({ type: 'escape' }, event);
    event.preventDefault();
    if (svgNode.hasPointerCapture(pointerId)) svgNode.releasePointerCapture(pointerId);
  });

  svgNode.addEventListener('keydown', (event) => {
    const now = current();
    if (tool.phase !== 'idle' || now === null) return;
    const handle = handleOf(event.target);
    const index = handle !== null ? handleIndex(handle) : now.selected;
    const point = index === null ? undefined : controlPoint(index);
    if (index === null || point === undefined) return;
    const action = pointKeyAction(event, index, point) ?? insertKeyAction(event, index, now.design);
    if (action === null) return;
    event.preventDefault();
    // An inserted point lands where the snap puts it; a key's nudge moves by its own step.
    if (action.type === 'design/insertPoint') {
      if (handle !== null) options.focusWhenDrawn(action.index);
      dispatch(snapped(action, event), event);
    } else dispatch(action, event);
  });
  // On the container: Chrome makes an SVG element with focus listeners a tab stop itself.
  container.addEventListener('focusin', (event) => {
    const handle = handleOf(event.target);
    const now = current();
    if (handle === null || tool.phase !== 'idle' || now === null) return;
    const index = handleIndex(handle);
    if (index !== now.selected) dispatch({ type: 'selection/select', index }, event);
  });
  svgNode.addEventListener('dblclick', (event) => {
    const now = current();
    if (handleOf(event.target) !== null || now === null) return;
    event.preventDefault();
    const { data: point } = screenAndData(event);
    const { points, closed } = now.design;
    dispatch(snapped({ type: 'design/insertPoint', index: insertionIndex(points, closed, point), point }, event), event);
  });
}
