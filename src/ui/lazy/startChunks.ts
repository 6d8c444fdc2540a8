import type { LinkExtras } from '../../state/link/extras';
import type { AppState } from '../../state/types';
import { preload, type Chunk } from './chunk';
import { compareChunk, detailsChunk, fileToolsChunk, nonvisualChunk } from './chunks';
import { whenIdle } from '../idle';

/**
 * Starts loading the chunks whose views the first frame of this state shows: side by side's, and the teaching
 * panels' for a link's figure or sweep. Null when it needs none. A failure is left to those views to tell.
 */
export function loadForStart(state: AppState, extras: LinkExtras | undefined): Promise<void> | null {
  const needed: Chunk<unknown>[] = [];
  if (state.design.compare !== undefined) needed.push(compareChunk);
  if (extras !== undefined && Object.keys(extras).length > 0) needed.push(detailsChunk);
  if (needed.length === 0) return null;
  return Promise.all(needed.map((chunk) => chunk.load().catch(() => {}))).then(() => {});
}

/**
 * While the chunks the first frame needs are on their way, the page is laid out but not painted, so that it
 * never shows one editor before two, or a figure's drawing before its overlays; then it is drawn again.
 */
export function holdPaintUntil(root: HTMLElement, loading: Promise<void> | null, draw: () => void): void {
  if (loading === null) return;
  root.style.visibility = 'hidden';
  void loading.then(() => {
    root.style.visibility = '';
    draw();
  });
}

/** After the first frame, in idle time: every chunk, so that each is ready (and cached for offline use) before it is needed. */
export function preloadAfterFirstFrame(): void {
  requestAnimationFrame(() => whenIdle(() => void preload([detailsChunk, nonvisualChunk, compareChunk, fileToolsChunk])));
}
