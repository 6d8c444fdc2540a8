import { MAX_LESSON_STEPS } from '../../core/budgets';
import { t } from '../../i18n/catalog';
import type { Lesson } from '../../state/course/lesson';
import type { AppState } from '../../state/types';
import { appendElement, labelFor, textButton, uniqueId } from '../dom';
import { setFlag, setText } from '../draw/domWrites';
import { createLinkCopier } from '../toolbar/copyLink';
import type { Dispatch, View } from '../view';
import { exportLesson } from './lessonFiles';
import { lessonLink } from './lessonLinks';
import { createStepForm } from './stepForm';

/**
 * The lesson editor: the lesson's title, its steps (each can be opened, moved and deleted), the form of the step
 * shown, Add step (records what is shown now after it), Copy lesson link (the whole lesson, packed into the link)
 * and Export lesson (a JSON file). A lesson too long for a link says so beside Export lesson.
 */
export function createLessonEditor(container: HTMLElement, options: { readonly dispatch: Dispatch; readonly getState: () => AppState }): View {
  const { dispatch, getState } = options;
  const doc = container.ownerDocument;
  container.classList.add('course-editor');
  const heading = appendElement('h2', container, 'course-editor-heading', t('course.editor'));
  heading.id = uniqueId('course-editor');
  container.setAttribute('aria-labelledby', heading.id);
  const notify = (kind: 'info' | 'warning' | 'error', text: string): void => dispatch({ type: 'notices/notify', kind, text });

  const titleWrap = appendElement('div', container, 'course-field course-field-lesson');
  const title = doc.createElement('input');
  title.id = uniqueId('course-lesson-title');
  titleWrap.append(labelFor(title, t('course.lessonTitle')), title);
  title.addEventListener('input', () => dispatch({ type: 'course/setTitle', title: title.value }));

  const steps = appendElement('ol', container, 'course-steps');
  const form = createStepForm(container, dispatch, () => getState().course.step);

  const actions = appendElement('div', container, 'course-editor-actions');
  const add = textButton(actions, t('course.addStep'), 'course-add-step', (event) => {
    const { lesson } = getState().course;
    dispatch({ type: 'course/addStep', title: t('course.stepName', { n: (lesson?.steps.length ?? 0) + 1 }) }, event);
  });
  add.title = t('course.addStep.title');
  const record = textButton(actions, t('course.record'), 'course-record', (event) => dispatch({ type: 'course/recordStep', index: getState().course.step }, event));
  record.title = t('course.record.title');
  const copyButton = textButton(actions, t('course.copyLink'), 'course-copy-link', () => {
    const { lesson } = getState().course;
    if (lesson === null || lesson.steps.length === 0) return;
    void lessonLink(lesson, doc.location).then((made) => {
      if (made.ok) return copy(made.link);
      if (made.tooLong !== undefined) {
        setText(linkStatus, t('course.tooLong', { length: made.tooLong, max: made.max }));
        setFlag(linkStatus, 'hidden', false);
        exportButton.focus();
        return;
      }
      notify('error', t('course.packFailed', { reason: made.error }));
    });
  });
  const copy = createLinkCopier(actions, notify, { field: t('course.copyLink'), copied: t('course.copied'), selected: t('course.copied') });
  const exportButton = textButton(actions, t('course.export'), 'course-export', () => {
    const { lesson } = getState().course;
    if (lesson !== null) exportLesson(doc, lesson);
  });
  textButton(actions, t('course.done'), 'course-done', (event) => dispatch({ type: 'course/setEditing', editing: false }, event));
  const linkStatus = appendElement('p', container, 'course-link-status');
  linkStatus.setAttribute('role', 'status');
  linkStatus.hidden = true;

  let shownLesson: Lesson | null = null;
  let shownStep = -1;

  function showSteps(lesson: Lesson, current: number): void {
    steps.replaceChildren();
    lesson.steps.forEach((step, index) => {
      const item = appendElement('li', steps, 'course-step-item');
      item.toggleAttribute('data-current', index === current);
      const open = textButton(item, `${index + 1}. ${step.title || t('course.stepName', { n: index + 1 })}`, 'course-step-open', (event) => dispatch({ type: 'course/goto', step: index }, event));
      if (index === current) open.setAttribute('aria-current', 'step');
      const buttons = appendElement('span', item, 'course-step-buttons');
      const up = textButton(buttons, '↑', 'course-step-up', (event) => dispatch({ type: 'course/moveStep', index, by: -1 }, event));
      up.setAttribute('aria-label', `${t('course.moveUp')} ${index + 1}`);
      up.title = t('course.moveUp');
      up.disabled = index === 0;
      const down = textButton(buttons, '↓', 'course-step-down', (event) => dispatch({ type: 'course/moveStep', index, by: 1 }, event));
      down.setAttribute('aria-label', `${t('course.moveDown')} ${index + 1}`);
      down.title = t('course.moveDown');
      down.disabled = index === lesson.steps.length - 1;
      const remove = textButton(buttons, '×', 'course-step-delete', (event) => dispatch({ type: 'course/deleteStep', index }, event));
      remove.setAttribute('aria-label', `${t('course.delete')} ${index + 1}`);
      remove.title = t('course.delete');
    });
  }

  return {
    render(state) {
      const { lesson, editing, step } = state.course;
      const shown = lesson !== null && editing;
      setFlag(container, 'hidden', !shown);
      if (!shown) return;
      if (doc.activeElement !== title && title.value !== lesson.title) title.value = lesson.title;
      if (lesson !== shownLesson || step !== shownStep) {
        if (lesson.steps !== shownLesson?.steps || step !== shownStep) showSteps(lesson, step);
        if (shownLesson !== null && lesson !== shownLesson) setFlag(linkStatus, 'hidden', true);
        shownLesson = lesson;
        shownStep = step;
      }
      form.render(lesson.steps[step] ?? null);
      setFlag(copyButton, 'disabled', lesson.steps.length === 0);
      setFlag(record, 'disabled', lesson.steps.length === 0);
      setFlag(add, 'disabled', lesson.steps.length >= MAX_LESSON_STEPS);
    },
  };
}
