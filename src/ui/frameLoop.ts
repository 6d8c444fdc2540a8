import { frameParams, planFrame, samePlan, type FramePlan, type FrameView } from '../state/planFrame';
import type { Store } from '../state/store';
import type { AppState } from '../state/types';
import type { ComputeClient } from '../worker/client';
import type { LocalCompute } from '../worker/localCompute';
import type { FrameResult } from '../worker/protocol';
import { drawsNow } from './frameBudget';
import { whenIdle as idleCallback, type IdleTime } from './idle';
import type { LatencyProbe } from './latency';
import type { FramePredictor } from './predictedFrame';
import type { View } from './view';

/** Longest the panels wait after a frame with new input. */
export const PANEL_DELAY_MS = 100;
/** Drawing time after which the panels left wait for the next idle period, once they are overdue. */
const PANEL_SLICE_MS = 8;
/** What a panel not drawn yet is taken to cost. */
const FIRST_PANEL_MS = 4;
/**
 * Drawing time after which a frame leaves the views left (in order: the editor first, whose fit to the curve may
 * ask for another frame) to the next animation frame, until every view has been drawn once: each view's first
 * drawing builds its elements, and all of them in one frame made a long task at load. A frame's worth, not less:
 * until the last view is drawn the page is hidden, and a page that waits for its curve should find it whole soon after.
 */
export const FIRST_FRAME_MS = 16;

/** What the frame loop drives: the store it reads, where frames are computed, and the views it draws. */
export interface FrameLoopOptions {
  readonly store: Store;
  readonly client: ComputeClient;
  readonly local: LocalCompute;
  /** Drawn in the animation frame: the editor, the controls, the charts, the notices. */
  readonly views: readonly View[];
  /**
   * Views among `views` that may wait one frame (the φ and mask charts): once every view has been drawn, each is drawn
   * in the frame only while it fits in FRAME_DRAW_MS (ui/frameBudget.ts), otherwise in the next frame.
   */
  readonly deferrable?: readonly View[];
  /** The view among `deferrable` that the newest input came from, if any (a mask bar dragged): it never waits. */
  readonly touched?: () => View | null;
  /** Drawn in the next idle period, within PANEL_DELAY_MS: the properties and teaching panels. */
  readonly panels: readonly View[];
  /** The editor's view of the data, for the 'auto' level. */
  readonly view: () => FrameView;
  readonly latency: LatencyProbe;
  readonly predictor: FramePredictor;
  /** Told how long each draw of the views took. */
  readonly onDrawn?: (ms: number) => void;
  /** Told once, when every view has been drawn (the page's first draw may take several frames: FIRST_FRAME_MS). */
  readonly onFirstDrawn?: () => void;
  readonly requestAnimationFrame?: (callback: (time: number) => void) => void;
  readonly whenIdle?: (callback: (idle: IdleTime) => void, timeoutMs: number) => void;
  /** The planner (planFrame; a test may place frames itself). */
  readonly plan?: typeof planFrame;
}

export interface FrameLoop {
  /** Draws in the next animation frame (once, however often it is asked). */
  schedule(): void;
  /**
   * Computes the frame the state needs now, if it is the main thread's to compute, instead of in the next
   * animation frame: called in a task before the first frame, it keeps that frame's task short.
   */
  prepare(): void;
  /**
   * Computes ahead a part of the scheme's data for the frame prepare() will compute (LocalCompute.warm): called in
   * tasks before it while it returns true.
   */
  warm(): boolean;
}

/**
 * input → action → store → one render per animation frame. The frame that planFrame asks for is
 * computed where it is cheapest: within the main thread's budget, synchronously in the animation frame that
 * draws it, with the worker's own computeFrame; otherwise by the worker, asked at once after the input's
 * dispatch, newest wins. The views are drawn in the animation frame, the panels when the page is next idle.
 */
export function createFrameLoop(options: FrameLoopOptions): FrameLoop {
  const { store, client, local, views, panels, latency, predictor } = options;
  const plan = options.plan ?? planFrame;
  let planned: { readonly state: AppState; readonly pixelsPerUnit: number; readonly plan: FramePlan | null } | null = null;
  const nextFrame = options.requestAnimationFrame ?? ((callback: (time: number) => void) => requestAnimationFrame(callback));
  const whenIdle = options.whenIdle ?? idleCallback;
  let renderScheduled = false;
  let askScheduled = false;
  let panelsScheduled = false;
  // While the frame loop itself dispatches inside a render, it draws right after: no second render is asked for.
  let rendering = false;
  let shown: FrameResult | null = null;
  let panelFrame: FrameResult | null = null;
  let retired = new Set<FrameResult>();
  let learned: FrameResult | null = null;
  // Until every view has been drawn once: what each was drawn from, so that the next frame skips those done.
  let firstDraws: Map<View, readonly [AppState, FrameResult | null]> | null = new Map();
  // The state each panel last drew, and when the panels were first asked for since they were all up to date.
  const panelStates = new Map<View, AppState>();
  // How long each panel took to draw last time: one that does not fit in the idle time left waits for more.
  const panelCosts = new Map<View, number>();
  let panelsAsked = 0;
  const deferrable = new Set(options.deferrable ?? []);
  // How long each deferrable view took to draw last time; those that wait for the next frame; and whether anything
  // but them asked for the next frame (an input, a reply, a resize): a frame for them alone draws only from them on.
  const lateCosts = new Map<View, number>();
  let late = new Set<View>();
  let asked = false;
  let drawMs = 0;

  function record(id: number, plan: FramePlan): void {
    latency.requested(id);
    predictor.requested(id, plan.design);
    store.dispatch({ type: 'frame/requested', id, plan });
  }

  function receive(response: ReturnType<LocalCompute['compute']>): void {
    if (response.type === 'frame') store.dispatch({ type: 'frame/received', result: response });
    else store.dispatch({ type: 'frame/failed', error: response.error, restarted: false });
  }

  /** The plan for the state and view now: the listener and the animation frame both ask, and one is made once. */
  function planNow(): FramePlan | null {
    const state = store.getState();
    const view = options.view();
    if (planned === null || planned.state !== state || planned.pixelsPerUnit !== view.pixelsPerUnit) {
      planned = { state, pixelsPerUnit: view.pixelsPerUnit, plan: plan(state, view, local.rate()) };
    }
    return planned.plan;
  }

  /** Asks for the frame the state needs, if not asked yet; small frames only from inside an animation frame. */
  function ask(inFrame: boolean): void {
    const state = store.getState();
    const next = planNow();
    if (next === null || samePlan(next, state.frame.request?.plan)) return;
    const params = frameParams(next);
    if (next.where === 'local') {
      if (!inFrame) return;
      const id = client.supersede();
      record(id, next);
      receive(local.compute(params, id));
      return;
    }
    record(client.request(params), next);
  }

  function render(time: number): void {
    renderScheduled = false;
    const begun = performance.now();
    const waiting = late;
    late = new Set();
    const redraw = asked || waiting.size === 0;
    asked = false;
    rendering = true;
    try {
      latency.frame(time);
      // A zoom changes the auto level; asking again is free when nothing changed.
      ask(true);
    } finally {
      rendering = false;
    }
    const state = store.getState();
    const frame = state.frame.result;
    const start = performance.now();
    // A drag of a large scene is drawn now, from the last frame shifted by linearity; the worker's frame replaces it.
    const predicted = predictor.predict(frame, state);
    const drawn = predicted?.frame ?? frame;
    // The views after one that waited may read it (the hover readout reads φ's scales): they are drawn again after it.
    const from = redraw ? 0 : views.findIndex((view) => waiting.has(view));
    const touched = options.touched?.() ?? null;
    for (const view of views.slice(from)) {
      if (firstDraws !== null) {
        const last = firstDraws.get(view);
        if (last !== undefined && last[0] === state && last[1] === drawn) continue;
        if (performance.now() - start > FIRST_FRAME_MS) {
          requestFrame();
          return;
        }
        firstDraws.set(view, [state, drawn]);
      } else if (deferrable.has(view) && view !== touched && !drawsNow({ spent: performance.now() - begun, cost: lateCosts.get(view), waited: waiting.has(view) })) {
        late.add(view);
        continue;
      }
      const before = performance.now();
      view.render(state, drawn);
      if (deferrable.has(view)) lateCosts.set(view, performance.now() - before);
    }
    // Asked for after this frame's microtasks: what waits for the frame that drew the curve (an observer of it) comes first in the next.
    if (late.size > 0) queueMicrotask(requestFrame);
    if (firstDraws !== null) {
      firstDraws = null;
      options.onFirstDrawn?.();
    }
    // A frame that draws only the views that waited finishes the one before it: the readout gives both together.
    drawMs = (redraw ? 0 : drawMs) + performance.now() - start;
    options.onDrawn?.(drawMs);
    latency.drawn(predicted?.newestId ?? frame?.id ?? null);
    if (frame !== shown) retire(shown);
    shown = frame;
    schedulePanels();
  }

  /**
   * The panels not yet drawn from the newest state, in order, in idle time. A panel is drawn when its last
   * drawing time fits in the time left before the next frame, so that the next frame starts on time; once they
   * are overdue (the idle callback's timeout, PANEL_DELAY_MS after they were asked for), after PANEL_SLICE_MS
   * of drawing the rest waits for the next idle period, so that no task grows long.
   */
  function renderPanels(idle: IdleTime): void {
    panelsScheduled = false;
    const start = performance.now();
    for (const view of panels) {
      const state = store.getState();
      if (panelStates.get(view) === state) continue;
      const fits = idle.didTimeout ? performance.now() - start <= PANEL_SLICE_MS : idle.timeRemaining() >= (panelCosts.get(view) ?? FIRST_PANEL_MS);
      if (!fits) {
        schedulePanels();
        return;
      }
      const before = performance.now();
      view.render(state, state.frame.result);
      panelCosts.set(view, performance.now() - before);
      panelStates.set(view, state);
    }
    panelsAsked = 0;
    const frame = store.getState().frame.result;
    if (frame !== panelFrame) retire(panelFrame);
    panelFrame = frame;
  }

  /**
   * A frame no view holds any more gives its buffers back: the worker's are transferred to it, the main
   * thread's go to its pool. A predicted curve is a copy and is left to the collector.
   */
  function retire(frame: FrameResult | null): void {
    if (frame !== null) retired.add(frame);
    const held = new Set([shown, panelFrame, store.getState().frame.result]);
    const keep = new Set<FrameResult>();
    for (const old of retired) {
      if (held.has(old)) keep.add(old);
      else if (!local.recycle(old)) client.recycle(old);
    }
    retired = keep;
  }

  function schedulePanels(): void {
    const state = store.getState();
    if (panelsScheduled) return;
    if (panels.every((view) => panelStates.get(view) === state)) {
      panelsAsked = 0;
      return;
    }
    const now = performance.now();
    if (panelsAsked === 0) panelsAsked = now;
    panelsScheduled = true;
    whenIdle(renderPanels, Math.max(1, PANEL_DELAY_MS - (now - panelsAsked)));
  }

  function requestFrame(): void {
    if (renderScheduled) return;
    renderScheduled = true;
    nextFrame(render);
  }

  function schedule(): void {
    asked = true;
    requestFrame();
  }

  store.subscribe((state) => {
    const result = state.frame.result;
    if (result !== null && result !== learned) {
      learned = result;
      local.learn(result);
    }
    if (rendering) return;
    schedule();
    if (askScheduled) return;
    askScheduled = true;
    // After the dispatch, never inside the listener: a large frame goes to the worker from the input's own task.
    queueMicrotask(() => {
      askScheduled = false;
      ask(false);
    });
  });
  function prepare(): void {
    rendering = true;
    try {
      ask(true);
    } finally {
      rendering = false;
    }
  }

  function warm(): boolean {
    const next = planNow();
    if (next === null || next.where !== 'local' || samePlan(next, store.getState().frame.request?.plan)) return false;
    return local.warm(frameParams(next));
  }

  return { schedule, prepare, warm };
}
