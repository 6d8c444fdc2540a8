import { t } from '../../i18n/catalog';
import { builtinLesson } from '../../state/course/builtin/local';
import { BUILTIN_LESSON_IDS } from '../../state/course/builtinIds';
import { appendElement, textButton, uniqueId } from '../dom';
import type { Dispatch } from '../view';
import { createLessonImport } from './lessonFiles';

export interface LessonList {
  open(): void;
}

/**
 * The Lessons dialog: the built-in lessons from the papers, each a button that opens its first step, and New
 * lesson and Import lesson. Escape, Close or a choice shuts it.
 */
export function createLessonList(parent: HTMLElement, dispatch: Dispatch): LessonList {
  const dialog = appendElement('dialog', parent, 'course-list');
  const heading = appendElement('h2', dialog, 'course-list-heading', t('course.list.title'));
  heading.id = uniqueId('course-list');
  dialog.setAttribute('aria-labelledby', heading.id);
  appendElement('p', dialog, 'course-list-intro', t('course.list.intro'));

  appendElement('h3', dialog, 'course-list-group', t('course.list.builtin'));
  const list = appendElement('ul', dialog, 'course-list-items');
  for (const id of BUILTIN_LESSON_IDS) {
    const lesson = builtinLesson(id);
    const item = appendElement('li', list);
    const button = textButton(item, lesson.title, 'course-list-lesson', (event) => {
      dialog.close();
      dispatch({ type: 'course/loaded', lesson, ref: { kind: 'builtin', id }, step: 0, open: true }, event);
    });
    button.dataset.lesson = id;
    const about = appendElement('p', item, 'course-list-summary', `${lesson.summary ?? ''} ${t('course.list.steps', { count: lesson.steps.length })}.`.trim());
    about.id = uniqueId('course-summary');
    button.setAttribute('aria-describedby', about.id);
  }

  appendElement('h3', dialog, 'course-list-group', t('course.list.yours'));
  const own = appendElement('div', dialog, 'course-list-actions');
  textButton(own, t('course.new'), 'course-new', (event) => {
    dialog.close();
    dispatch({ type: 'course/new', title: t('course.defaultTitle') }, event);
  });
  const pick = createLessonImport(parent, dispatch);
  textButton(own, t('course.import'), 'course-import', () => {
    dialog.close();
    pick();
  });
  const close = textButton(appendElement('div', dialog, 'course-list-close'), t('course.close'), undefined, () => dialog.close());
  dialog.addEventListener('click', (event) => {
    if (event.target !== dialog) return;
    const box = dialog.getBoundingClientRect();
    const inside = event.clientX >= box.left && event.clientX <= box.right && event.clientY >= box.top && event.clientY <= box.bottom;
    if (!inside) dialog.close();
  });

  return {
    open() {
      if (!dialog.open) dialog.showModal();
      (dialog.querySelector<HTMLButtonElement>('.course-list-lesson') ?? close).focus();
    },
  };
}
