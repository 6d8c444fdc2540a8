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

/** The toolbar's file tools: Export JSON, SVG and PNG, Saved designs, and the reading of an imported file. */
export const fileToolsChunk = createChunk(() => import('../toolbar/fileTools'));

/** d3-zoom's pan and zoom of the editors, asked for as soon as an editor is made (editor/viewport.ts). */
export const zoomChunk = createChunk(() => import('../editor/zoomBehavior'));

/**
 * The lessons: the player, the list of lessons, the lesson editor, the built-in lessons and the reducer of a lesson
 * shown (ui/course/courseChunk.ts), installed before anything of the chunk can dispatch.
 */
export const courseChunk = createChunk(() =>
  import('../course/courseChunk').then((module) => {
    module.installLessons();
    return module;
  }),
);

/** The curve, φ and the mask by ear and in words: Listen, Describe, Data table, the marker, the live description. */
export const nonvisualChunk = createChunk(() => import('../nonvisual/nonvisualChunk'));
