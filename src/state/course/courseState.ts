import type { Lesson, LessonRef } from './lesson';

// Its own file, importing only types: defaults.ts needs it, and course.ts reaches the link and the figures, which need defaults.ts.
/** The lesson playing or being written, and where in it the student is. View state: not in the history or the autosave. */
export interface CourseState {
  readonly lesson: Lesson | null;
  /** What the link's lesson= holds for it: a built-in id or the packed lesson; null while a written lesson is not packed yet. */
  readonly ref: LessonRef | null;
  /** The step shown, from 0. */
  readonly step: number;
  /** How many of the step's hints are shown. */
  readonly hints: number;
  /** The lesson editor is open (New lesson, Edit lesson). */
  readonly editing: boolean;
  /** A link named a lesson that is still being loaded (ui/course/lessonLoader.ts), and the step it asked for. */
  readonly request: { readonly ref: LessonRef; readonly step: number } | null;
}

export const initialCourse: CourseState = { lesson: null, ref: null, step: 0, hints: 0, editing: false, request: null };
