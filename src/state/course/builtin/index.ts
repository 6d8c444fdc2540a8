import type { BUILTIN_LESSON_IDS } from '../builtinIds';
import type { Lesson } from '../lesson';
import { blendingBasis } from './blendingBasis';
import { dilation } from './dilation';
import { hAndPhi } from './hAndPhi';
import { shapePreservation } from './shapePreservation';

/** The built-in lessons by id, in the list's order (builtinIds.ts names them for the link). */
export const BUILTIN_LESSONS: Readonly<Record<(typeof BUILTIN_LESSON_IDS)[number], Lesson>> = {
  'h-and-phi': hAndPhi,
  'dilation-smoothness': dilation,
  'shape-preservation': shapePreservation,
  'blending-bbasis': blendingBasis,
};
