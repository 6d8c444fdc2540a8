import { initialState } from '../../../src/state/defaults';
import { createStore, type Store } from '../../../src/state/store';
import type { Action, AppState, Design } from '../../../src/state/types';
import type { Dispatch, View } from '../../../src/ui/view';

export interface Mounted {
  readonly root: HTMLElement;
  readonly store: Store;
  /** Every action the view dispatched, in order. */
  readonly actions: Action[];
  /** Draws the view from the store's state now, as the frame loop would in the next animation frame. */
  readonly render: () => void;
}

/**
 * A view mounted in the test's document on a real store and reducer: what it dispatches changes the state, and
 * each change is drawn at once, as the app draws in the next frame. The root is removed by unmount().
 */
export function mount(create: (root: HTMLElement, dispatch: Dispatch) => View, design?: Design, state: AppState = initialState(design)): Mounted {
  const root = document.createElement('div');
  document.body.append(root);
  const store = createStore(state);
  const actions: Action[] = [];
  const dispatch: Dispatch = (action) => {
    actions.push(action);
    store.dispatch(action);
  };
  const view = create(root, dispatch);
  const render = (): void => view.render(store.getState(), null);
  store.subscribe(render);
  render();
  return { root, store, actions, render };
}

export function unmount(): void {
  document.body.replaceChildren();
}

type PointerInit = { readonly x?: number; readonly y?: number; readonly pointerId?: number; readonly pointerType?: string; readonly button?: number };

/** A pointer event as the browser sends it: bubbling, cancelable, with coordinates and a pointer id. */
export function pointer(target: Element, type: 'pointerdown' | 'pointermove' | 'pointerup' | 'pointercancel', init: PointerInit = {}): void {
  const { x = 0, y = 0, pointerId = 1, pointerType = 'mouse', button = 0 } = init;
  const win = target.ownerDocument.defaultView!;
  target.dispatchEvent(new win.PointerEvent(type, { bubbles: true, cancelable: true, composed: true, clientX: x, clientY: y, pointerId, pointerType, button, isPrimary: true }));
}

export function key(target: Element, keyName: string, init: KeyboardEventInit = {}): void {
  const win = target.ownerDocument.defaultView!;
  target.dispatchEvent(new win.KeyboardEvent('keydown', { bubbles: true, cancelable: true, key: keyName, ...init }));
}

/** Types text into an input and fires what a person's edit fires: input, then change. */
export function typeInto(input: HTMLInputElement, text: string): void {
  const win = input.ownerDocument.defaultView!;
  input.value = text;
  input.dispatchEvent(new win.Event('input', { bubbles: true }));
  input.dispatchEvent(new win.Event('change', { bubbles: true }));
}
