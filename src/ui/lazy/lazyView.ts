import type { AppState } from '../../state/types';
import type { FrameResult } from '../../worker/protocol';
import type { View } from '../view';
import type { Chunk } from './chunk';
import { clearLoadError, loadErrorText, showLoadError } from './loadError';

export interface LazyViewOptions<M> {
  readonly chunk: Chunk<M>;
  /** Builds the view from its module, once, as soon as the module is there (whether or not it is needed yet). */
  readonly build: (module: M) => View;
  /** Whether this state needs the view now: its render then asks for the chunk at once. Always, unless given. */
  readonly needed?: (state: AppState) => boolean;
  /** What the view is, for the message when its chunk fails to load: "The Figures panel". */
  readonly what: string;
  /** Where the message stands in place of the view; without one, the message is a notice. */
  readonly container?: HTMLElement;
  /** Tells the user that the chunk did not load, when there is no container to tell it in. */
  readonly notify?: (text: string) => void;
}

/**
 * A view whose code arrives after the first frame. Until it has, a render only remembers what it was given;
 * the view built on arrival draws that at once, and every render after it goes straight to the view.
 */
export function lazyView<M>(options: LazyViewOptions<M>): View {
  const { chunk, container, needed = () => true } = options;
  let view: View | null = null;
  let last: readonly [AppState, FrameResult | null] | null = null;
  let asked = false;
  chunk.whenLoaded((module) => {
    if (container !== undefined) clearLoadError(container);
    view = options.build(module);
    if (last !== null) view.render(...last);
  });
  const failed = (error: unknown): void => {
    const text = loadErrorText(options.what, error);
    if (container !== undefined) showLoadError(container, text);
    else options.notify?.(text);
  };
  return {
    render(state, frame) {
      last = [state, frame];
      if (view !== null) return view.render(state, frame);
      // Asked once while needed: a failure is told once, not in every frame; a need that comes again asks again.
      if (!needed(state)) {
        asked = false;
        return;
      }
      if (asked) return;
      asked = true;
      chunk.load().catch(failed);
    },
  };
}
