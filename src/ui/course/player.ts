import { t } from '../../i18n/catalog';
import { taskStatus } from '../../state/course/checks';
import type { Lesson, LessonStep } from '../../state/course/lesson';
import type { AppState } from '../../state/types';
import { appendElement, textButton, uniqueId } from '../dom';
import { setAttr, setFlag, setText } from '../draw/domWrites';
import type { Dispatch, View } from '../view';
import { renderMarkdown } from './markdown';

export interface PlayerOptions {
  readonly dispatch: Dispatch;
  readonly getState: () => AppState;
  /** Edit lesson: the editor opens beside the player. */
  readonly onEdit?: () => void;
}

/**
 * The player bar of the lesson shown: Previous step and Next step, "Step k of n", the step's title, citation and
 * text, and its task with its status (Task done once every check holds), its hints and Reset step. Each step opens
 * its state as one undo step (state/course/course.ts); the student may change anything, and Reset step puts it back.
 */
export function createPlayer(container: HTMLElement, options: PlayerOptions): View {
  const { dispatch, getState } = options;
  const doc = container.ownerDocument;
  container.classList.add('course-player');
  container.setAttribute('aria-label', t('course.player'));

  const head = appendElement('div', container, 'course-head');
  const lessonTitle = appendElement('p', head, 'course-lesson-title');
  const nav = appendElement('div', head, 'course-nav');
  nav.setAttribute('role', 'group');
  nav.setAttribute('aria-label', t('course.player'));
  const go = (by: 1 | -1, event: Event): void => dispatch({ type: 'course/goto', step: getState().course.step + by }, event);
  const previous = textButton(nav, t('course.previous'), 'course-previous', (event) => go(-1, event));
  previous.title = t('course.previous.title');
  const position = appendElement('span', nav, 'course-position');
  position.setAttribute('aria-live', 'polite');
  const next = textButton(nav, t('course.next'), 'course-next', (event) => go(1, event));
  next.title = t('course.next.title');

  // Close lesson, at the bar's corner as a dialog's close is: the row of the step's buttons stays one row.
  const exit = textButton(head, '×', 'course-exit', (event) => dispatch({ type: 'course/close' }, event));
  exit.setAttribute('aria-label', t('course.exit'));
  exit.title = t('course.exit');

  const body = appendElement('div', container, 'course-body');
  const stepTitle = appendElement('h2', body, 'course-step-title');
  const cite = appendElement('p', body, 'course-cite');
  const text = appendElement('div', body, 'course-text');
  const empty = appendElement('p', body, 'course-empty', t('course.noSteps'));

  const task = appendElement('section', body, 'course-task');
  const taskHeading = appendElement('h3', task, 'course-task-heading', t('course.task'));
  taskHeading.id = uniqueId('course-task');
  task.setAttribute('aria-labelledby', taskHeading.id);
  const taskText = appendElement('div', task, 'course-task-text');
  // What each check found, shown with the task; the status says it too, in one sentence, for a screen reader.
  const shownDetails = appendElement('p', task, 'course-details');
  shownDetails.setAttribute('aria-hidden', 'true');
  const hints = appendElement('ol', task, 'course-hints');

  // The verdict stays in sight beside the buttons, however long the text above it scrolls.
  const actions = appendElement('div', container, 'course-actions');
  const status = appendElement('p', actions, 'course-status');
  status.setAttribute('role', 'status');
  const verdict = appendElement('strong', status, 'course-verdict');
  const details = appendElement('span', status, 'visually-hidden');
  const hint = textButton(actions, t('course.hint'), 'course-hint', (event) => dispatch({ type: 'course/hint' }, event));
  hint.title = t('course.hint.title');
  // The button is named Hint whatever the count; which hint comes next is shown beside, and said as its description.
  const hintCounter = appendElement('span', hint, 'course-hint-count');
  hintCounter.setAttribute('aria-hidden', 'true');
  const reset = textButton(actions, t('course.reset'), 'course-reset', (event) => dispatch({ type: 'course/goto', step: getState().course.step }, event));
  reset.title = t('course.reset.title');
  const edit = textButton(actions, t('course.edit'), 'course-edit', (event) => {
    dispatch({ type: 'course/setEditing', editing: true }, event);
    options.onEdit?.();
  });

  let shownLesson: Lesson | null = null;
  let shownStep: LessonStep | null = null;
  let shownHints = -1;

  function showStep(lesson: Lesson, step: LessonStep | null): void {
    setText(lessonTitle, lesson.title);
    setText(stepTitle, step?.title ?? '');
    setText(cite, step?.cite ?? '');
    setFlag(cite, 'hidden', (step?.cite ?? '') === '');
    text.replaceChildren(...(step === null ? [] : renderMarkdown(doc, step.text)));
    taskText.replaceChildren(...(step?.task === undefined ? [] : renderMarkdown(doc, step.task.text)));
    setFlag(empty, 'hidden', step !== null);
    setFlag(stepTitle, 'hidden', step === null);
  }

  return {
    render(state) {
      const { lesson, step: index, hints: hintCount, editing } = state.course;
      setFlag(container, 'hidden', lesson === null);
      if (lesson === null) {
        shownLesson = null;
        return;
      }
      const step = lesson.steps[index] ?? null;
      if (lesson !== shownLesson || step !== shownStep) {
        showStep(lesson, step);
        shownLesson = lesson;
        shownStep = step;
        shownHints = -1;
      }
      const count = lesson.steps.length;
      setText(position, count === 0 ? t('course.position', { k: 0, n: 0 }) : t('course.position', { k: index + 1, n: count }));
      setFlag(previous, 'disabled', index <= 0);
      setFlag(next, 'disabled', index >= count - 1);
      setFlag(reset, 'disabled', step === null);
      setFlag(edit, 'hidden', editing);

      const stepTask = step?.task;
      setFlag(task, 'hidden', stepTask === undefined);
      setFlag(status, 'hidden', stepTask === undefined);
      if (stepTask === undefined) {
        setFlag(hint, 'hidden', true);
        return;
      }
      const found = taskStatus(stepTask, state);
      setText(verdict, found.done ? t('course.taskDone') : t('course.taskOpen'));
      setAttr(status, 'data-done', found.done ? '' : null);
      const said = found.checks.map((check) => `${check.met === true ? '✓' : '✗'} ${check.what} (${check.detail})`).join('; ');
      setText(details, ` ${said}`);
      setText(shownDetails, said);
      const total = stepTask.hints.length;
      setFlag(hint, 'hidden', total === 0);
      setFlag(hint, 'disabled', hintCount >= total);
      const counted = hintCount < total && total > 1;
      setText(hintCounter, counted ? t('course.hintCount', { k: hintCount + 1, n: total }) : '');
      setAttr(hint, 'aria-description', counted ? t('course.hintOf', { k: hintCount + 1, n: total }) : null);
      if (hintCount !== shownHints) {
        shownHints = hintCount;
        hints.replaceChildren(...stepTask.hints.slice(0, hintCount).map((hintText) => {
          const item = doc.createElement('li');
          item.append(...renderMarkdown(doc, hintText));
          return item;
        }));
      }
    },
  };
}
