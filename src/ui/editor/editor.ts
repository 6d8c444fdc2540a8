import { limitExists } from '../../core/index';
import { pointer, select } from 'd3-selection';
import type { Action, AppState, Point } from '../../state/types';
import type { ErrorResult, FrameResult } from '../../worker/protocol';
import type { Dispatch, View } from '../view';
import { dragTransition, IDLE, type DragState, type ToolEvent } from './dragTool';
import { insertionIndex } from './geometry';
import { createHandles, handleIndex, handleOf, type HandleLayer } from './handles';
import { insertKeyAction } from './insertKey';
import { pointKeyAction } from './keyboard';
import { dotsPath, polygonPath, polylinePath, polylinesPath } from './paths';
import { drawnUnjoined } from '../format/limitKind';
import { setAttr } from '../draw/domWrites';
import { activeElementIn } from '../dom';
import { claimTouch } from '../touchClaim';
import { createViewport } from './viewport';
import { resizedTransform, type Size } from './resizeView';
import { fitTransform, matrixAttribute, pointBounds, toData, withNearCoordinates, type Bounds, type ViewTransform } from './viewTransform';
import { t } from '../../i18n/catalog';

export interface EditorView extends View {
  render(state: AppState, frame: FrameResult | ErrorResult | null): void;
  /** The current zoom scale in screen pixels per data unit. */
  pixelsPerUnit(): number;
  /** Frames the control points, with a margin. */
  fit(): void;
  /** Frames the control points at the next render, once a newly loaded design is in the state. */
  requestFit(): void;
  /**
   * A named group in data coordinates for teaching overlays: under the live curve (pinned curves, sweeps, combs),
   * or over it (the iterations' level-k polygon, marks on the curve).
   */
  dataLayer(name: string, position?: 'under' | 'over'): SVGGElement;
  /** Hides or shows the live limit curve (the iterations can show the polygons alone). */
  setCurveHidden(hidden: boolean): void;
  /** A named group in screen coordinates above the handles, for tools such as the line tool. */
  screenLayer(name: string): SVGGElement;
  /** The current data → screen transform. */
  transform(): ViewTransform;
  /** Moves the view to t as the user's own pan or zoom (the keyboard's): kept, not refitted, on resize. */
  setView(t: ViewTransform): void;
  /** Calls listener whenever the view pans or zooms; returns a function that removes it. */
  onTransform(listener: (t: ViewTransform) => void): () => void;
  /** Whether a drag on the background pans the view (on at start); a tool that draws there turns it off. Wheel zoom stays. */
  setBackgroundPan(enabled: boolean): void;
  /** A named group in screen coordinates under the drawing, for backdrops such as the grid. */
  backLayer(name: string): SVGGElement;
  /** Where dragged and inserted points go: the snap to grid passes them through this (identity at start). */
  setSnap(snap: PointSnap): void;
}

/** Maps a dragged or inserted point to where it lands; the event says e.g. whether Alt is held. */
export type PointSnap = (point: Point, event: Event) => Point;

export interface EditorOptions {
  /** Called when a pan or zoom ends, e.g. to re-resolve the 'auto' level. */
  onViewChange?(pixelsPerUnit: number): void;
  /**
   * The store's state now. Input handlers read it rather than the last rendered state: a render may wait a frame
   * for the worker, and a second key press in that time must move the point from where the first one put it.
   */
  getState?(): AppState;
}

const FIT_MARGIN = 40;
const EMPTY_BOUNDS: Bounds = { minX: -1, minY: -1, maxX: 1, maxY: 1 };

/** The live curve editor: control polygon, level polygons and limit curve, with draggable handles. */
export function createEditor(container: HTMLElement, dispatch: Dispatch, options: EditorOptions = {}): EditorView {
  const svg = select(container)
    .append('svg')
    .attr('class', 'editor-canvas')
    .attr('aria-label', t('editor.name'))
    .attr('role', 'group');
  const svgNode = svg.node() as SVGSVGElement;
  const back = svg.append('g').attr('class', 'backdrop');
  const data = svg.append('g').attr('class', 'data');
  const overlays = data.append('g').attr('class', 'overlays');
  const layerPath = (className: string) => data.append('path').attr('class', className).attr('vector-effect', 'non-scaling-stroke');
  const levels = layerPath('level');
  const polygon = layerPath('polygon');
  const curve = layerPath('curve').attr('role', 'img').attr('aria-label', t('editor.curve'));
  const over = data.append('g').attr('class', 'overlays-over');
  const [levelsNode, polygonNode, curveNode] = [levels.node()!, polygon.node()!, curve.node()!];
  const handles: HandleLayer = svg.append('g').attr('class', 'handles');
  const handleView = createHandles(handles);
  const tools = svg.append('g').attr('class', 'tools');
  const transformListeners = new Set<(t: ViewTransform) => void>();
  const namedLayer = (parent: typeof overlays, name: string): SVGGElement => {
    const existing = parent.select<SVGGElement>(`g[data-layer="${name}"]`);
    if (!existing.empty()) return existing.node()!;
    return parent.append('g').attr('data-layer', name).node()!;
  };

  let state: AppState | null = null;
  let drawnSelected: number | null = null;
  let tool: DragState = IDLE;
  let fitPending = true;
  // Whether the view is still the fitted one: a resize then fits again; once the user pans or zooms, it keeps their view.
  let fitted = false;
  // A fit made for a design (at load, or asked for) frames its curve too, and the curve comes in later frames, at
  // the level the fitted view asks for: they are fitted again, until the user moves the view or changes the design.
  let fitFor: AppState['design'] | null | undefined = null;
  let fittedFrame: FrameResult | null = null;
  let drawnSize: Size = [0, 0];
  let backgroundPan = true;
  let snap: PointSnap = (point) => point;
  const snapped = (action: Action, source: Event): Action =>
    action.type === 'design/movePoint' || action.type === 'design/insertPoint' ? { ...action, point: snap(action.point, source) } : action;
  // What the paths show now, so that a render rebuilds only the path strings whose inputs changed.
  let drawn: { points: readonly Point[] | null; closed: boolean; frame: FrameResult | null | undefined; showLevels: boolean } = {
    points: null, closed: false, frame: undefined, showLevels: false,
  };

  const viewport = createViewport(svgNode, {
    onChange(t, byUser) {
      if (byUser) [fitPending, fitted, fitFor] = [false, false, undefined];
      data.attr('transform', matrixAttribute(t));
      handleView.position(t);
      for (const listener of transformListeners) listener(t);
    },
    onEnd(t) {
      options.onViewChange?.(t.k);
    },
    canPan: (target) => backgroundPan && handleOf(target) === null,
    onLoadError: (text) => dispatch({ type: 'notices/notify', kind: 'error', text }),
  });

  const size = (): [number, number] => {
    const box = svgNode.getBoundingClientRect();
    return [box.width, box.height];
  };

  // The new tool state is in place before dispatching, in case a dispatch renders synchronously.
  const step = (event: ToolEvent, source: Event): void => {
    const result = dragTransition(tool, event);
    tool = result.state;
    for (const action of result.actions) dispatch(snapped(action, source), source);
  };

  const current = (): AppState | null => options.getState?.() ?? state;
  const controlPoint = (index: number): Point | undefined => current()?.design.points[index];

  const screenAndData = (event: PointerEvent | MouseEvent): { screen: Point; data: Point } => {
    const screen = pointer(event, svgNode) as [number, number];
    return { screen, data: toData(viewport.transform(), screen) };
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
    dispatch(action.type === 'design/insertPoint' ? snapped(action, event) : action, event);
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

  function fit(): void {
    const [width, height] = size();
    viewport.resize(width, height);
    const polygon = pointBounds(state?.design.points ?? []);
    const bounds = polygon === null ? EMPTY_BOUNDS : drawn.frame == null ? polygon : withNearCoordinates(polygon, drawn.frame.curve);
    viewport.setTransform(fitTransform(bounds, width, height, FIT_MARGIN));
    fitPending = width === 0 || height === 0;
    fitted = true;
    if (fitFor === null && state !== null) fitFor = state.design;
    fittedFrame = drawn.frame ?? null;
  }

  // A rotated phone, a resized window or a mode change refits the view.
  new ResizeObserver((entries) => {
    const box = entries[entries.length - 1]?.contentRect;
    if (box === undefined) return;
    const before = drawnSize;
    drawnSize = [box.width, box.height];
    viewport.resize(box.width, box.height);
    if (state === null) return;
    if (fitPending || fitted) fit();
    else viewport.setTransform(resizedTransform(viewport.transform(), before, drawnSize));
  }).observe(svgNode);

  function drawPaths(next: AppState, frame: FrameResult | ErrorResult | null): void {
    const { points, closed } = next.design;
    const curveFrame = frame?.type === 'frame' ? frame : null;
    if (points !== drawn.points || closed !== drawn.closed) setAttr(polygonNode, 'd', polygonPath(points, closed));
    if (curveFrame !== drawn.frame || closed !== drawn.closed) {
      // A mask without a limit has control points and level polygons, but no curve to draw (limitExists); a limit
      // that is not continuous is drawn as its exact points: joining them would draw a curve that is not there.
      const exists = curveFrame !== null && limitExists(curveFrame.info);
      const unjoined = exists && drawnUnjoined(curveFrame.info);
      setAttr(curveNode, 'class', unjoined ? 'curve curve-dots' : 'curve');
      setAttr(curveNode, 'd', !exists ? '' : unjoined ? dotsPath(curveFrame.curve) : polylinePath(curveFrame.curve, closed));
    }
    if (curveFrame !== drawn.frame || closed !== drawn.closed || next.showLevels !== drawn.showLevels) {
      setAttr(levelsNode, 'd', next.showLevels && curveFrame !== null ? polylinesPath(curveFrame.levels, closed) : '');
    }
    drawn = { points, closed, frame: curveFrame, showLevels: next.showLevels };
  }

  function drawHandles(next: AppState, t: ViewTransform): void {
    const active = activeElementIn(container);
    const focused = active instanceof SVGElement && handles.node()?.contains(active) ? handleIndex(active) : null;
    handleView.draw(next.design.points, next.selected, t);
    // Deleting the focused last point removes its node; keep focus in the editor on its neighbour.
    if (focused !== null && !active?.isConnected) {
      const last = next.design.points.length - 1;
      if (last >= 0) handleView.nodes()[Math.min(focused, last)]?.focus({ preventScroll: true });
    } else if (focused !== null && focused === drawnSelected && next.selected !== null && next.selected !== focused) {
      // Focus follows a selection that moved while a handle had it (a point inserted after the focused one).
      handleView.nodes()[next.selected]?.focus({ preventScroll: true });
    }
    drawnSelected = next.selected;
  }

  return {
    render(next, frame) {
      state = next;
      drawPaths(next, frame);
      drawHandles(next, viewport.transform());
      if (fitFor != null && next.design !== fitFor) fitFor = undefined;
      if (fitPending || (fitFor !== undefined && fitted && drawn.frame != null && drawn.frame !== fittedFrame)) fit();
    },
    pixelsPerUnit: () => viewport.transform().k,
    fit,
    requestFit() {
      fitPending = true;
      fitFor = null;
    },
    dataLayer: (name, position = 'under') => namedLayer(position === 'over' ? over : overlays, name),
    setCurveHidden(hidden) {
      curve.attr('visibility', hidden ? 'hidden' : null);
    },
    screenLayer: (name) => namedLayer(tools, name),
    transform: () => viewport.transform(),
    setView(t) { [fitPending, fitted, fitFor] = [false, false, undefined]; viewport.setTransform(t); },
    onTransform(listener) {
      transformListeners.add(listener);
      return () => transformListeners.delete(listener);
    },
    setBackgroundPan(enabled) {
      backgroundPan = enabled;
    },
    backLayer: (name) => namedLayer(back, name),
    setSnap(next) {
      snap = next;
    },
  };
}
