import { t } from '../../i18n/catalog';
import { clause } from '../messages';
import { addNotice } from '../notices';
import type { Action, AppState } from '../types';
import { initialCourse, type CourseState } from './courseState';
import { MAX_LESSON_STEPS as MAX_STEPS } from '../../core/budgets';
import { sameRef, type Lesson, type LessonRef, type LessonStep } from './lesson';
import { recordStepState, stepOpening } from './stepState';

export { initialCourse, type CourseState };

export type StepPatch = Partial<Pick<LessonStep, 'title' | 'text' | 'cite' | 'task'>> & { readonly removeTask?: boolean };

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

const withCourse = (state: AppState, course: Partial<CourseState>): AppState => ({ ...state, course: { ...state.course, ...course } });
const clampStep = (lesson: Lesson, step: number): number => Math.min(lesson.steps.length - 1, Math.max(0, Math.floor(step)));

/** Opens a step's state through the app's reducer, the actions a link would take, then shows the step. */
function openStep(state: AppState, step: number, reduce: Reduce): AppState {
  const { lesson } = state.course;
  if (lesson === null || lesson.steps.length === 0) return state;
  const index = clampStep(lesson, step);
  const opening = stepOpening(lesson.steps[index]!.state, state);
  if (opening.error !== undefined) {
    return { ...withCourse(state, { step: index, hints: 0 }), notices: addNotice(state.notices, 'error', t('course.stepNotOpened', { n: index + 1, reason: clause(opening.error) }), 'course') };
  }
  let next = opening.actions.reduce(reduce, state);
  for (const text of opening.warnings) next = { ...next, notices: addNotice(next.notices, 'warning', text) };
  return withCourse(next, { step: index, hints: 0 });
}

/** A link's step= past the lesson's end shows the last step, and says so. */
function missingStep(state: AppState, lesson: Lesson, step: number): AppState {
  if (step < lesson.steps.length || lesson.steps.length === 0) return state;
  const text = t('course.stepMissing', { count: lesson.steps.length, step: Math.floor(step) + 1 });
  return { ...state, notices: addNotice(state.notices, 'warning', text, 'course') };
}

/** A written lesson changed: it is no longer what its packed link says, until the loader packs it again. */
function edited(state: AppState, lesson: Lesson, step = state.course.step): AppState {
  return withCourse(state, { lesson, ref: null, step: Math.min(Math.max(0, step), Math.max(0, lesson.steps.length - 1)) });
}

function withStep(lesson: Lesson, index: number, make: (step: LessonStep) => LessonStep): Lesson {
  return { ...lesson, steps: lesson.steps.map((step, i) => (i === index ? make(step) : step)) };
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
    case 'course/at': {
      if (course.request !== null) return withCourse(state, { request: { ...course.request, step: Math.max(0, Math.floor(action.step)) } });
      if (lesson === null || lesson.steps.length === 0) return state;
      const step = clampStep(lesson, action.step);
      return missingStep(step === course.step ? state : withCourse(state, { step, hints: 0 }), lesson, action.step);
    }
    case 'course/loaded': {
      const loaded = withCourse(state, { lesson: action.lesson, ref: action.ref, request: null, editing: false, hints: 0, step: clampStep(action.lesson, action.step) });
      return missingStep(action.open ? openStep(loaded, action.step, reduce) : loaded, action.lesson, action.step);
    }
    case 'course/failed':
      return { ...withCourse(state, { request: null }), notices: addNotice(state.notices, 'error', action.error, 'course') };
    case 'course/goto':
      return lesson === null ? state : openStep(state, action.step, reduce);
    case 'course/hint': {
      const hints = lesson?.steps[course.step]?.task?.hints.length ?? 0;
      return course.hints >= hints ? state : withCourse(state, { hints: course.hints + 1 });
    }
    case 'course/close':
      return lesson === null && course.request === null ? state : withCourse(state, initialCourse);
    case 'course/new':
      return withCourse(state, { lesson: { format: 'ripplet-lesson/1', title: action.title, steps: [] }, ref: null, step: 0, hints: 0, editing: true, request: null });
    case 'course/setEditing':
      return lesson === null || course.editing === action.editing ? state : withCourse(state, { editing: action.editing });
    case 'course/setTitle':
      return lesson === null || lesson.title === action.title ? state : edited(state, { ...lesson, title: action.title });
    case 'course/addStep': {
      if (lesson === null || lesson.steps.length >= MAX_STEPS) return state;
      const at = lesson.steps.length === 0 ? 0 : course.step + 1;
      const step: LessonStep = { title: action.title, text: '', state: recordStepState(state) };
      return edited(state, { ...lesson, steps: [...lesson.steps.slice(0, at), step, ...lesson.steps.slice(at)] }, at);
    }
    case 'course/recordStep':
      if (lesson?.steps[action.index] === undefined) return state;
      return edited(state, withStep(lesson, action.index, (step) => ({ ...step, state: recordStepState(state) })));
    case 'course/editStep': {
      if (lesson?.steps[action.index] === undefined) return state;
      const { removeTask, ...patch } = action.patch;
      return edited(state, withStep(lesson, action.index, (step) => {
        const next = { ...step, ...patch };
        if (removeTask === true) delete (next as { task?: unknown }).task;
        return next;
      }));
    }
    case 'course/moveStep': {
      const to = action.index + action.by;
      if (lesson === null || lesson.steps[action.index] === undefined || lesson.steps[to] === undefined) return state;
      const steps = [...lesson.steps];
      [steps[action.index], steps[to]] = [steps[to]!, steps[action.index]!];
      const step = course.step === action.index ? to : course.step === to ? action.index : course.step;
      return edited(state, { ...lesson, steps }, step);
    }
    case 'course/deleteStep': {
      if (lesson?.steps[action.index] === undefined) return state;
      const step = course.step > action.index ? course.step - 1 : course.step;
      return edited(state, { ...lesson, steps: lesson.steps.filter((_, i) => i !== action.index) }, step);
    }
    case 'course/packed':
      if (action.lesson !== lesson || action.text === null) return state;
      return withCourse(state, { ref: { kind: 'packed', text: action.text } });
  }
}
