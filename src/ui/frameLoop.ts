import { frameParams, frameRequestFor, samePlan, type FrameView } from '../state/frameRequest';
import type { Store } from '../state/store';
import type { ComputeClient } from '../worker/client';
import type { FrameResult } from '../worker/protocol';
import type { LatencyProbe } from './latency';
import type { FramePredictor } from './predictedFrame';
import type { View } from './view';

/** What the frame loop drives: the store it reads, the worker it asks, and the views it draws. */
export interface FrameLoopOptions {
  readonly store: Store;
  readonly client: ComputeClient;
  readonly views: readonly View[];
  /** The editor's view of the data, for the 'auto' level. */
  readonly view: () => FrameView;
  readonly latency: LatencyProbe;
  readonly predictor: FramePredictor;
  /** Told how long each draw of all views took. */
  readonly onDrawn?: (ms: number) => void;
  readonly requestAnimationFrame?: (callback: () => void) => void;
}

export interface FrameLoop {
  /** Draws in the next animation frame (once, however often it is asked). */
  schedule(): void;
}

/**
 * input → action → store → one render per animation frame. After each change it asks for the frame that
 * frameRequestFor decides (a microtask, so never from inside the store's listener), records the request
 * with frameRequested, and draws every view from the state's newest frame, or a drag shifted by linearity.
 */
export function createFrameLoop(options: FrameLoopOptions): FrameLoop {
  const { store, client, views, latency, predictor } = options;
  const nextFrame = options.requestAnimationFrame ?? ((callback: () => void) => requestAnimationFrame(callback));
  let renderScheduled = false;
  let askScheduled = false;
  // The worker's frame drawn last: its buffers go back to the worker once a newer one is drawn.
  let drawnFrame: FrameResult | null = null;

  function ask(): void {
    askScheduled = false;
    const state = store.getState();
    const plan = frameRequestFor(state, options.view());
    if (plan === null || samePlan(plan, state.frame.request?.plan)) return;
    const id = client.request(frameParams(plan));
    latency.requested(id);
    predictor.requested(id, plan.design);
    store.dispatch({ type: 'frameRequested', id, plan });
  }

  function render(): void {
    renderScheduled = false;
    // A zoom changes the auto level; asking again is free when nothing changed.
    ask();
    const state = store.getState();
    const frame = state.frame.result;
    const start = performance.now();
    // A drag of one point is drawn now, from the last frame shifted by linearity; the worker's frame replaces it.
    const predicted = predictor.predict(frame, state);
    for (const view of views) view.render(state, predicted?.frame ?? frame);
    options.onDrawn?.(performance.now() - start);
    latency.drawn(predicted?.newestId ?? frame?.id ?? null);
    // No view keeps a frame's arrays after drawing a newer one, so the old curve buffers go back to the worker
    // (only the worker's: a predicted curve is the main thread's own array).
    if (drawnFrame && drawnFrame !== frame) client.recycle(drawnFrame);
    drawnFrame = frame;
  }

  function schedule(): void {
    if (renderScheduled) return;
    renderScheduled = true;
    nextFrame(render);
  }

  store.subscribe(() => {
    schedule();
    if (askScheduled) return;
    askScheduled = true;
    queueMicrotask(ask);
  });
  return { schedule };
}
