import type { AppState, Point } from '../../state/types';
import type { ErrorResult, FrameResult } from '../../worker/protocol';
import type { View } from '../view';
import type { ViewTransform } from './viewTransform';

export interface EditorView extends View {
  render(state: AppState, frame: FrameResult | ErrorResult | null): void;
  /** The current zoom scale in screen pixels per data unit. */
  pixelsPerUnit(): number;
  /** Frames the control points, with a margin. */
  fit(): void;
  /** Frames the control points at the next render, once a newly loaded design is in the state. */
  requestFit(): void;
  /**
   * A named group in data coordinates for teaching overlays: under the live curve (pinned curves, sweeps, combs),
   * or over it (the iterations' level-k polygon, marks on the curve).
   */
  dataLayer(name: string, position?: 'under' | 'over'): SVGGElement;
  /** Hides or shows the live limit curve (the iterations can show the polygons alone). */
  setCurveHidden(hidden: boolean): void;
  /** A named group in screen coordinates above the handles, for tools such as the line tool. */
  screenLayer(name: string): SVGGElement;
  /** The current data → screen transform. */
  transform(): ViewTransform;
  /** Moves the view to t as the user's own pan or zoom (the keyboard's): kept, not refitted, on resize. */
  setView(t: ViewTransform): void;
  /** Calls listener whenever the view pans or zooms; returns a function that removes it. */
  onTransform(listener: (t: ViewTransform) => void): () => void;
  /** Whether a drag on the background pans the view (on at start); a tool that draws there turns it off. Wheel zoom stays. */
  setBackgroundPan(enabled: boolean): void;
  /** A named group in screen coordinates under the drawing, for backdrops such as the grid. */
  backLayer(name: string): SVGGElement;
  /** Where dragged and inserted points go: the snap to grid passes them through this (identity at start). */
  setSnap(snap: PointSnap): void;
}

/** Maps a dragged or inserted point to where it lands; the event says e.g. whether Alt is held. */
export type PointSnap = (point: Point, event: Event) => Point;

export interface EditorOptions {
  /** Called when a pan or zoom ends, e.g. to re-resolve the 'auto' level. */
  onViewChange?(pixelsPerUnit: number): void;
  /**
   * The store's state now. Input handlers read it rather than the last rendered state: a render may wait a frame
   * for the worker, and a second key press in that time must move the point from where the first one put it.
   */
  getState?(): AppState;
}
