/** The ids of the built-in lessons (their data is in builtin/, loaded with the lesson player), in the list's order. */
export const BUILTIN_LESSON_IDS = ['h-and-phi', 'dilation-smoothness', 'shape-preservation', 'blending-bbasis'] as const;
