import type { ViewTransform } from './viewTransform';

/** The parts of a KeyboardEvent the view keys read. */
export interface ViewKey {
  readonly key: string;
  readonly shiftKey: boolean;
  readonly ctrlKey: boolean;
  readonly metaKey: boolean;
  readonly altKey: boolean;
}

/** One zoom step scales by this; one pan step moves a tenth of the drawing (Shift: half of it). */
export const ZOOM_STEP = 1.25;
const PAN_SHARE = 0.1;
const PAN_SHARE_LARGE = 0.5;

const PAN: Readonly<Record<string, readonly [number, number]>> = { ArrowLeft: [1, 0], ArrowRight: [-1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };

/**
 * The view after a key on the drawing of `size` pixels: + (or =) zooms in and − out about its centre, Ctrl (or ⌘)
 * with an arrow pans it (the content moves the other way, as a scroll does); null for any other key.
 */
export function keyViewTransform(t: ViewTransform, press: ViewKey, size: readonly [number, number]): ViewTransform | null {
  if (press.altKey) return null;
  const zoom = press.key === '+' || press.key === '=' ? ZOOM_STEP : press.key === '-' || press.key === '−' ? 1 / ZOOM_STEP : null;
  if (zoom !== null && !press.ctrlKey && !press.metaKey) {
    const [cx, cy] = [size[0] / 2, size[1] / 2];
    return { k: t.k * zoom, x: cx - (cx - t.x) * zoom, y: cy - (cy - t.y) * zoom };
  }
  const pan = PAN[press.key];
  if (pan === undefined || !(press.ctrlKey || press.metaKey)) return null;
  const share = press.shiftKey ? PAN_SHARE_LARGE : PAN_SHARE;
  return { k: t.k, x: t.x + pan[0] * share * size[0], y: t.y + pan[1] * share * size[1] };
}
