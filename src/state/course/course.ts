import { addNotice } from '../notices';
import type { Action, AppState } from '../types';
import { initialCourse, type CourseState } from './courseState';
import { sameRef, type Lesson, type LessonRef, type LessonStep, type LessonTask } from './lesson';

export { initialCourse, type CourseState };

/**
 * An edit of a step: the fields given replace the step's; `taskPatch` replaces only the task's fields it gives, in the
 * step's task as it is when the edit lands (a new one if it has none), so that two edits sent before the form is drawn
 * again both hold.
 */
export type StepPatch = Partial<Pick<LessonStep, 'title' | 'text' | 'cite' | 'task'>> & {
  readonly removeTask?: boolean;
  readonly taskPatch?: Partial<LessonTask>;
};

/** The task a step gets when its first check is chosen. */
export const NEW_TASK: LessonTask = Object.freeze({ text: '', checks: [{ check: 'curve-convex' }], hints: [] });

export type CourseAction =
  /** From a link's lesson= and step= keys: the lesson is resolved (or unpacked) by the course loader. */
  | { readonly type: 'course/request'; readonly ref: LessonRef | null }
  /** From step=: the step of the lesson asked for or shown, without opening its state (the link holds that). */
  | { readonly type: 'course/at'; readonly step: number }
  /** The lesson a request asked for, or one chosen from the list or imported: shown at `step`, whose state opens if `open`. */
  | { readonly type: 'course/loaded'; readonly lesson: Lesson; readonly ref: LessonRef | null; readonly step: number; readonly open: boolean }
  | { readonly type: 'course/failed'; readonly error: string }
  /** Opens step `step` (from 0): its state as one undo step. Reset step is a go to the step shown. */
  | { readonly type: 'course/goto'; readonly step: number }
  | { readonly type: 'course/hint' }
  | { readonly type: 'course/close' }
  | { readonly type: 'course/new'; readonly title: string }
  | { readonly type: 'course/setEditing'; readonly editing: boolean }
  | { readonly type: 'course/setTitle'; readonly title: string }
  /** Records what is shown now as a new step after the one shown (Add step), or over step `index` (Record state). */
  | { readonly type: 'course/addStep'; readonly title: string }
  | { readonly type: 'course/recordStep'; readonly index: number }
  | { readonly type: 'course/editStep'; readonly index: number; readonly patch: StepPatch }
  | { readonly type: 'course/moveStep'; readonly index: number; readonly by: 1 | -1 }
  | { readonly type: 'course/deleteStep'; readonly index: number }
  /** The packed text of `lesson` for the link (null: too long for one), from the course loader. */
  | { readonly type: 'course/packed'; readonly lesson: Lesson; readonly text: string | null };

export function isCourseAction(action: { readonly type: string }): action is CourseAction {
  return action.type.startsWith('course/');
}

type Reduce = (state: AppState, action: Action) => AppState;

/** The course actions the first download reduces itself: a link's lesson= and step=, a failed load, Close lesson. */
type LinkAction = Extract<CourseAction, { readonly type: 'course/request' | 'course/failed' | 'course/close' }>;
/** The others, which only the lessons' chunk dispatches, or which change nothing until a lesson has loaded. */
export type LessonAction = Exclude<CourseAction, LinkAction>;

export const withCourse = (state: AppState, course: Partial<CourseState>): AppState => ({ ...state, course: { ...state.course, ...course } });
export const clampStep = (lesson: Lesson, step: number): number => Math.min(lesson.steps.length - 1, Math.max(0, Math.floor(step)));

let lessons: ((state: AppState, action: LessonAction, reduce: Reduce) => AppState) | null = null;

/** The lessons' chunk hands its reducer over when it arrives (lessonReducer.ts): a lesson is shown only after that. */
export function installLessonReducer(reducer: typeof lessons): void {
  lessons = reducer;
}

/** The app state after a course action; `reduce` is the app's reducer, through which a step's state opens. */
export function reduceCourse(state: AppState, action: CourseAction, reduce: Reduce): AppState {
  const { course } = state;
  const { lesson } = course;
  switch (action.type) {
    case 'course/request': {
      if (action.ref === null) return lesson === null && course.request === null ? state : withCourse(state, { lesson: null, ref: null, request: null, editing: false });
      if (sameRef(action.ref, course.ref) && lesson !== null) return course.request === null ? state : withCourse(state, { request: null });
      return withCourse(state, { request: { ref: action.ref, step: 0 } });
    }
    case 'course/failed':
      return { ...withCourse(state, { request: null }), notices: addNotice(state.notices, 'error', action.error, 'course') };
    case 'course/close':
      return lesson === null && course.request === null ? state : withCourse(state, initialCourse);
    case 'course/at':
      if (course.request !== null) return withCourse(state, { request: { ...course.request, step: Math.max(0, Math.floor(action.step)) } });
      return lessons === null ? state : lessons(state, action, reduce);
    default:
      return lessons === null ? state : lessons(state, action, reduce);
  }
}
