import { createChunk } from './chunk';

/*
 * The app's code beyond its first frame (the editor, the curve, φ, the mask and the sliders), in the chunks that
 * import() loads: each is asked for by the first view or button that needs it, and all of them when the page is
 * next idle after its first frame, so that each is there, and in the offline cache, before it is needed.
 */

/** The Properties panel, the teaching panels and the designer's cards (detailsChunk.ts). */
export const detailsChunk = createChunk(() => import('./detailsChunk'));

/** Side by side: the second editor with its sliders, charts and properties. */
export const compareChunk = createChunk(() => import('../compare/compareSide'));
