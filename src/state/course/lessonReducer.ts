import { MAX_LESSON_STEPS as MAX_STEPS } from '../../core/budgets';
import { t } from '../../i18n/catalog';
import { clause } from '../messages';
import { addNotice } from '../notices';
import { OVERLAYS_CAUSE } from '../teach/lifecycle';
import type { Action, AppState } from '../types';
import { clampStep, NEW_TASK, withCourse, type LessonAction } from './course';
import type { Lesson, LessonStep } from './lesson';
import { recordStepState, stepOpening } from './stepState';

type Reduce = (state: AppState, action: Action) => AppState;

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
  // What the step closes (the step before's figure, pins, sweep) is the lesson's doing: it needs no words on screen.
  next = { ...next, notices: next.notices.filter((notice) => notice.cause !== OVERLAYS_CAUSE || state.notices.includes(notice)) };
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

/**
 * The course actions of a lesson being shown or written: its steps opened, its hints, its edits. This is the
 * lessons' chunk's (ui/course/courseChunk.ts installs it): the first download holds only what a link's lesson= asks (course.ts).
 */
export function reduceLessons(state: AppState, action: LessonAction, reduce: Reduce): AppState {
  const { course } = state;
  const { lesson } = course;
  switch (action.type) {
    case 'course/at': {
      if (lesson === null || lesson.steps.length === 0) return state;
      const step = clampStep(lesson, action.step);
      return missingStep(step === course.step ? state : withCourse(state, { step, hints: 0 }), lesson, action.step);
    }
    case 'course/loaded': {
      const loaded = withCourse(state, { lesson: action.lesson, ref: action.ref, request: null, editing: false, hints: 0, step: clampStep(action.lesson, action.step) });
      return missingStep(action.open ? openStep(loaded, action.step, reduce) : loaded, action.lesson, action.step);
    }
    case 'course/goto':
      return lesson === null ? state : openStep(state, action.step, reduce);
    case 'course/hint': {
      const hints = lesson?.steps[course.step]?.task?.hints.length ?? 0;
      return course.hints >= hints ? state : withCourse(state, { hints: course.hints + 1 });
    }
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
      const { removeTask, taskPatch, ...patch } = action.patch;
      return edited(state, withStep(lesson, action.index, (step) => {
        const next = { ...step, ...patch };
        if (taskPatch !== undefined) next.task = { ...(step.task ?? NEW_TASK), ...taskPatch };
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
