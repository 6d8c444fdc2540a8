import type { AppState } from '../../state/types';
import type { FrameResult } from '../../worker/protocol';
import type { View } from '../view';
import type { Chunk } from './chunk';
import { whenIdle } from '../idle';
import { clearLoadError, loadErrorText, showLoadError } from './loadError';

export interface LazyViewOptions<M> {
  readonly chunk: Chunk<M>;
  /** Builds the view from its module, once: in the first idle period after the module is there, or at a render before it. */
  readonly build: (module: M) => View;
  /** Whether this state needs the view now: its render then asks for the chunk at once. Always, unless given. */
  readonly needed?: (state: AppState) => boolean;
  /** What the view is, for the message when its chunk fails to load: "The Figures panel". */
  readonly what: string;
  /** Where the message stands in place of the view; without one, the message is a notice. */
  readonly container?: HTMLElement;
  /** Built in the task that brings the chunk, for a view the page waits for (a link's first frame holds its paint for it). */
  readonly atOnce?: boolean;
  /** Runs the build after the chunk's arrival otherwise: in the page's next idle period unless given. */
  readonly whenIdle?: (build: () => void) => void;
  /** Tells the user that the chunk did not load, when there is no container to tell it in. */
  readonly notify?: (text: string) => void;
}

/**
 * A view whose code arrives after the first frame. Until it has, a render only remembers what it was given;
 * the view, built in the first idle period after arrival (or by the first render after it), draws that at once, and
 * every render after it goes straight to the view.
 */
export function lazyView<M>(options: LazyViewOptions<M>): View {
  const { chunk, container, needed = () => true, whenIdle: later = (build: () => void) => void whenIdle(build) } = options;
  let view: View | null = null;
  let last: readonly [AppState, FrameResult | null] | null = null;
  let asked = false;
  const built = (module: M): void => {
    if (view !== null) return;
    if (container !== undefined) clearLoadError(container);
    view = options.build(module);
    if (last !== null) view.render(...last);
  };
  // Each view is built in an idle task of its own: the panels of one chunk built together made one long task.
  chunk.whenLoaded((module) => (options.atOnce === true ? built(module) : later(() => built(module))));
  const failed = (error: unknown): void => {
    const text = loadErrorText(options.what, error);
    if (container !== undefined) showLoadError(container, text);
    else options.notify?.(text);
  };
  return {
    render(state, frame) {
      last = [state, frame];
      if (view !== null) return view.render(state, frame);
      const module = chunk.loaded();
      if (module !== null) return built(module);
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
