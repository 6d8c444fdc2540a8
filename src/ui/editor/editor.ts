import { select } from 'd3-selection';
import type { AppState } from '../../state/types';
import type { FrameResult } from '../../worker/protocol';
import type { Dispatch } from '../view';
import { activeElementIn } from '../dom';
import { t } from '../../i18n/catalog';
import { createCurvePaths } from './curvePaths';
import { attachEditorInput } from './editorInput';
import type { EditorOptions, EditorView, PointSnap } from './editorView';
import { createHandles, handleIndex, handleOf, type HandleLayer } from './handles';
import { createViewport } from './viewport';
import { resizedTransform, type Size } from './resizeView';
import { fitTransform, matrixAttribute, pointBounds, withNearCoordinates, type Bounds, type ViewTransform } from './viewTransform';

export type { EditorOptions, EditorView, PointSnap } from './editorView';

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
  const paths = createCurvePaths(data);
  const over = data.append('g').attr('class', 'overlays-over');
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
  // A point inserted from a focused handle takes the focus once it is drawn, so that a second Insert adds after it.
  let focusInserted: number | null = null;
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

  attachEditorInput({
    svg: svgNode,
    container,
    dispatch,
    current: () => options.getState?.() ?? state,
    transform: () => viewport.transform(),
    snap: () => snap,
    focusWhenDrawn: (index) => (focusInserted = index),
  });

  function fit(): void {
    const [width, height] = size();
    viewport.resize(width, height);
    const polygon = pointBounds(state?.design.points ?? []);
    const frame = paths.frame();
    const bounds = polygon === null ? EMPTY_BOUNDS : frame == null ? polygon : withNearCoordinates(polygon, frame.curve);
    viewport.setTransform(fitTransform(bounds, width, height, FIT_MARGIN));
    fitPending = width === 0 || height === 0;
    fitted = true;
    if (fitFor === null && state !== null) fitFor = state.design;
    fittedFrame = frame ?? null;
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

  function drawHandles(next: AppState, t: ViewTransform): void {
    const active = activeElementIn(container);
    const focused = active instanceof SVGElement && handles.node()?.contains(active) ? handleIndex(active) : null;
    handleView.draw(next.design.points, next.selected, t);
    // Deleting the focused last point removes its node; keep focus in the editor on its neighbour.
    if (focused !== null && !active?.isConnected) {
      const last = next.design.points.length - 1;
      if (last >= 0) handleView.nodes()[Math.min(focused, last)]?.focus({ preventScroll: true });
    } else if (focusInserted !== null && next.selected === focusInserted && focused !== null) {
      handleView.nodes()[focusInserted]?.focus({ preventScroll: true });
    }
    focusInserted = null;
  }

  return {
    render(next, frame) {
      state = next;
      paths.draw(next, frame);
      drawHandles(next, viewport.transform());
      if (fitFor != null && next.design !== fitFor) fitFor = undefined;
      const drawnFrame = paths.frame();
      if (fitPending || (fitFor !== undefined && fitted && drawnFrame != null && drawnFrame !== fittedFrame)) fit();
    },
    pixelsPerUnit: () => viewport.transform().k,
    fit,
    requestFit() {
      fitPending = true;
      fitFor = null;
    },
    dataLayer: (name, position = 'under') => namedLayer(position === 'over' ? over : overlays, name),
    setCurveHidden: (hidden) => paths.setCurveHidden(hidden),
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
