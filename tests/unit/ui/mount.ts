import { initialState } from '../../../src/state/defaults';
import { createStore, type Store } from '../../../src/state/store';
import type { Action, AppState, Design } from '../../../src/state/types';
import type { Dispatch, View } from '../../../src/ui/view';
import type { FrameResult } from '../../../src/worker/protocol';

export interface Mounted {
  readonly root: HTMLElement;
  readonly store: Store;
  /** Every action the view dispatched, in order. */
  readonly actions: Action[];
  /** Draws the view from the store's state now, as the frame loop would in the next animation frame. */
  readonly render: () => void;
  /** Hands the view a computed frame, as the worker's reply would, and draws. */
  readonly show: (frame: FrameResult | null) => void;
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
  let frame: FrameResult | null = null;
  const render = (): void => view.render(store.getState(), frame);
  const show = (next: FrameResult | null): void => {
    frame = next;
    render();
  };
  store.subscribe(render);
  render();
  return { root, store, actions, render, show };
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

interface Matrix { readonly a: number; readonly b: number; readonly c: number; readonly d: number; readonly e: number; readonly f: number }
const IDENTITY: Matrix & { inverse(): Matrix } = { a: 1, b: 0, c: 0, d: 1, e: 0, f: 0, inverse: () => IDENTITY };

/**
 * happy-dom lays nothing out: an SVG's screen matrix is missing. Gives every <svg> the layout of one placed at the
 * page's origin at its natural scale and the given size, so that client coordinates are its own (d3's pointer() reads them so).
 */
export function layOutSvgAtOrigin(width = 400, height = 300): void {
  const proto = window.SVGSVGElement.prototype as unknown as Record<string, unknown>;
  proto['getScreenCTM'] = () => IDENTITY;
  proto['getBoundingClientRect'] = () => new window.DOMRect(0, 0, width, height);
  proto['createSVGPoint'] = () => ({
    x: 0,
    y: 0,
    matrixTransform(this: { x: number; y: number }, m: Matrix) {
      return { x: m.a * this.x + m.c * this.y + m.e, y: m.b * this.x + m.d * this.y + m.f };
    },
  });
}
