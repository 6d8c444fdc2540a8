/*
 * The public face of <ripplet-editor> (the npm package's ripplet/element, lib/element.d.ts): types only, so that
 * this file is its own declaration. docs/embed.md describes the attributes and the event.
 */

/** A design and its view, as ripplet:state and the change event give them (docs/embed.md). */
export interface RippletState {
  /** scheme (the family), its parameters (h, N, M, m, l or a), points, closed, ends, level. */
  readonly design: { readonly scheme: string; readonly points: readonly (readonly [number, number])[]; readonly closed: boolean; readonly [key: string]: unknown };
  /** figure (an id or null), present, embed, and any other view key of the share link. */
  readonly view: { readonly figure: string | null; readonly [key: string]: unknown };
  /** The share link of the design: the app's address followed by it opens the same. */
  readonly link: string;
}

/** A live subdivision-curve editor; each element has its own design, undo history and worker. */
export interface RippletEditorElement extends HTMLElement {
  /** The family: bspline, pitolli, gpp or custom (the scheme attribute). */
  scheme: string;
  h: number | undefined;
  n: number | undefined;
  m: number | undefined;
  /** The control points; set as [[x, y], …] or as the link writes them, "x,y;x,y;…". */
  points: readonly (readonly [number, number])[] | string;
  closed: boolean;
  /** A figure of the papers (pitolli-4, gpp-1, …) or null. */
  figure: string | null;
  /** Which controls are shown: "h", "scheme h n m", "none"; null for all. */
  controls: string | null;
  readonly: boolean;
  /** The design and view now. */
  readonly state: RippletState;
  /** Applies a partial design ({ h: 0.25, points: […] }) as one undo step; returns why it was refused, or null. */
  set(design: Readonly<Record<string, unknown>>): string | null;
  addEventListener<K extends keyof RippletEditorEventMap>(type: K, listener: (this: RippletEditorElement, event: RippletEditorEventMap[K]) => unknown, options?: boolean | AddEventListenerOptions): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | AddEventListenerOptions): void;
}

export interface RippletEditorEventMap extends HTMLElementEventMap {
  /** After each committed change of the design or figure (never during a drag), at most every 100 ms. */
  change: CustomEvent<RippletState>;
}

declare global {
  interface HTMLElementTagNameMap {
    'ripplet-editor': RippletEditorElement;
  }
}
