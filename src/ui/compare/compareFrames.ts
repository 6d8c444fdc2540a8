import { frameParams, planFrame, samePlan, type FrameView } from '../../state/planFrame';
import type { Store } from '../../state/store';
import type { AppState } from '../../state/types';
import { createComputeClient, type ComputeClient, type WorkerLike } from '../../worker/client';
import type { FrameResult } from '../../worker/protocol';
import type { FramePredictor } from '../predictedFrame';

export interface CompareFramesOptions {
  readonly store: Store;
  readonly spawn: () => WorkerLike;
  /** The second editor's state (its design and frame), or null while side by side is off. */
  readonly side: (state: AppState) => AppState | null;
  /** The second editor's view of the data, for its 'auto' level. */
  readonly view: () => FrameView;
  readonly predictor: FramePredictor;
}

export interface CompareFrames {
  /** Asks for the frame the second editor needs now, if it differs from the last one asked for. */
  ask(): void;
  /** Hands a drawn frame's buffers back to the second editor's worker (see ComputeClient.recycle). */
  recycle(frame: FrameResult): void;
  /** Test hook: makes the second editor's worker crash. */
  crash(): void;
}

/**
 * The second editor's frames, the way the frame loop asks for the first editor's: right after each change (in a
 * microtask), through the same planFrame and a compute client of its own, so that the first editor's worker
 * never computes the other scheme. The worker starts the first time side by side is on.
 */
export function createCompareFrames(options: CompareFramesOptions): CompareFrames {
  const { store, predictor } = options;
  let client: ComputeClient | null = null;
  let askScheduled = false;

  const start = (): ComputeClient =>
    createComputeClient({
      spawn: options.spawn,
      onFrame: (result) => store.dispatch({ type: 'compare/frameReceived', result }),
      onError: (error, { restarted }) => store.dispatch({ type: 'compare/frameFailed', error, restarted }),
    });

  function ask(): void {
    askScheduled = false;
    const state = store.getState();
    const side = options.side(state);
    if (side === null) return;
    const plan = planFrame(side, options.view(), null);
    if (plan === null || samePlan(plan, state.compare.frame.request?.plan)) return;
    client ??= start();
    const id = client.request(frameParams(plan));
    predictor.requested(id, plan.design);
    store.dispatch({ type: 'compare/frameRequested', id, plan });
  }

  store.subscribe(() => {
    if (askScheduled) return;
    askScheduled = true;
    queueMicrotask(ask);
  });
  return {
    ask,
    recycle: (frame) => client?.recycle(frame),
    crash: () => client?.crash(),
  };
}
