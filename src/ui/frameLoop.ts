import { frameParams, frameRequestFor, samePlan, type FramePlan, type FrameView } from '../state/frameRequest';
import type { Store } from '../state/store';
import type { AppState } from '../state/types';
import type { ComputeClient } from '../worker/client';
import type { LocalCompute } from '../worker/localCompute';
import type { FrameResult } from '../worker/protocol';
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
 * Drawing time after which the page's first frame leaves the views left (in order: the editor first) to the
 * next animation frame: each view's first drawing builds its elements, and all of them in one frame made a
 * long task at load.
 */
export const FIRST_FRAME_MS = 16;
/**
 * Time into an animation frame (its compute included) after which the views left wait for idle time, the
 * editor always drawn first: the frame that shows an input's limit curve then ends in time for the next one,
 * as a plain page's does.
 */
export const FRAME_VIEWS_MS = 4;
/**
 * Longest the views left over from frames wait, from the first frame that left them. Each is drawn in an
 * idle period long enough for its last drawing time: a task posted right after the frame ran before the next
 * one (Chromium holds tasks after input, not idle callbacks' deadlines) and a φ chart's redraw there made
 * that next frame, the one that shows the curve drawn, a frame late.
 */
export const LEFTOVER_DELAY_MS = 50;
/** Drawing time after which the views left over, once overdue, yield to the next idle period. */
const LEFTOVER_SLICE_MS = 8;

/** What the frame loop drives: the store it reads, where frames are computed, and the views it draws. */
export interface FrameLoopOptions {
  readonly store: Store;
  readonly client: ComputeClient;
  readonly local: LocalCompute;
  /** Drawn in the animation frame: the editor, the controls, the charts, the notices. */
  readonly views: readonly View[];
  /** Drawn in the next idle period, within PANEL_DELAY_MS: the properties and teaching panels. */
  readonly panels: readonly View[];
  /** The editor's view of the data, for the 'auto' level. */
  readonly view: () => FrameView;
  readonly latency: LatencyProbe;
  readonly predictor: FramePredictor;
  /** Told how long each draw of the views took. */
  readonly onDrawn?: (ms: number) => void;
  readonly requestAnimationFrame?: (callback: (time: number) => void) => void;
  /** Idle time for the panels and for the views a frame left over. */
  readonly whenIdle?: (callback: (idle: IdleTime) => void, timeoutMs: number) => void;
}

export interface FrameLoop {
  /** Draws in the next animation frame (once, however often it is asked). */
  schedule(): void;
  /**
   * Computes the frame the state needs now, if it is the main thread's to compute, instead of in the next
   * animation frame: called in a task before the first frame, it keeps that frame's task short.
   */
  prepare(): void;
}

/**
 * input → action → store → one render per animation frame. The frame that frameRequestFor asks for is
 * computed where it is cheapest: within the main thread's budget, synchronously in the animation frame that
 * draws it, with the worker's own computeFrame; otherwise by the worker, asked at once after the input's
 * dispatch, newest wins. The views are drawn in the animation frame, the panels when the page is next idle.
 */
export function createFrameLoop(options: FrameLoopOptions): FrameLoop {
  const { store, client, local, views, panels, latency, predictor } = options;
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
  let firstFrame = true;
  // The views a frame left to idle time, with what that frame drew; a new frame takes them over. leftSince is
  // when a frame first left views over since every view was drawn: frames that keep coming do not delay them.
  let leftOver: { state: AppState; drawn: FrameResult | null; next: number } | null = null;
  let leftSince = 0;
  let leftScheduled = false;
  const viewCosts = new Map<View, number>();
  // The state each panel last drew, and when the panels were first asked for since they were all up to date.
  const panelStates = new Map<View, AppState>();
  // How long each panel took to draw last time: one that does not fit in the idle time left waits for more.
  const panelCosts = new Map<View, number>();
  let panelsAsked = 0;

  function record(id: number, plan: FramePlan): void {
    latency.requested(id);
    predictor.requested(id, plan.design);
    store.dispatch({ type: 'frameRequested', id, plan });
  }

  function receive(response: ReturnType<LocalCompute['compute']>): void {
    if (response.type === 'frame') store.dispatch({ type: 'frameReceived', result: response });
    else store.dispatch({ type: 'frameFailed', error: response.error, restarted: false });
  }

  /** Asks for the frame the state needs, if not asked yet; small frames only from inside an animation frame. */
  function ask(inFrame: boolean): void {
    const state = store.getState();
    const plan = frameRequestFor(state, options.view());
    if (plan === null || samePlan(plan, state.frame.request?.plan)) return;
    const params = frameParams(plan);
    if (local.fits(params)) {
      if (!inFrame) return;
      const id = client.supersede();
      record(id, plan);
      receive(local.compute(params, id));
      return;
    }
    record(client.request(params), plan);
  }

  function render(time: number): void {
    renderScheduled = false;
    leftOver = null;
    const frameStart = performance.now();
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
    for (const [index, view] of views.entries()) {
      if (firstFrame && performance.now() - start > FIRST_FRAME_MS) {
        // Every view is drawn again in the next frame; those drawn already write nothing new.
        firstFrame = false;
        schedule();
        return;
      }
      if (!firstFrame && index > 0 && performance.now() - frameStart > FRAME_VIEWS_MS) {
        leftOver = { state, drawn, next: index };
        if (leftSince === 0) leftSince = performance.now();
        scheduleLeftOver();
        break;
      }
      drawView(view, state, drawn);
    }
    if (leftOver === null) leftSince = 0;
    firstFrame = false;
    options.onDrawn?.(performance.now() - start);
    latency.drawn(predicted?.newestId ?? frame?.id ?? null);
    if (frame !== shown) retire(shown);
    shown = frame;
    schedulePanels();
  }

  function drawView(view: View, state: AppState, drawn: FrameResult | null): void {
    const before = performance.now();
    view.render(state, drawn);
    viewCosts.set(view, performance.now() - before);
  }

  function scheduleLeftOver(): void {
    if (leftScheduled) return;
    leftScheduled = true;
    whenIdle(renderLeftOver, Math.max(1, LEFTOVER_DELAY_MS - (performance.now() - leftSince)));
  }

  /**
   * The views the last frame had no time for, in order, each in idle time that fits its last drawing time;
   * once overdue, in slices of LEFTOVER_SLICE_MS (at least one view each). Nothing once a frame drew them all.
   */
  function renderLeftOver(idle: IdleTime): void {
    leftScheduled = false;
    if (leftOver === null) return;
    const start = performance.now();
    const { state, drawn } = leftOver;
    let count = 0;
    while (leftOver.next < views.length) {
      const view = views[leftOver.next]!;
      const fits = idle.didTimeout ? count++ === 0 || performance.now() - start <= LEFTOVER_SLICE_MS : idle.timeRemaining() >= (viewCosts.get(view) ?? FIRST_PANEL_MS);
      if (!fits) {
        scheduleLeftOver();
        return;
      }
      leftOver.next++;
      drawView(view, state, drawn);
    }
    leftOver = null;
    leftSince = 0;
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

  function schedule(): void {
    if (renderScheduled) return;
    renderScheduled = true;
    nextFrame(render);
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

  return { schedule, prepare };
}
