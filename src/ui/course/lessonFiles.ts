import { MAX_LESSON_FILE_BYTES, MAX_LESSON_FILE_STEM } from '../../core/budgets';
import { t } from '../../i18n/catalog';
import { clause } from '../../state/messages';
import { lessonJson, readLessonText } from '../../state/course/schema';
import type { Lesson } from '../../state/course/lesson';
import { downloadText } from '../toolbar/download';
import type { Dispatch } from '../view';

/** The file name of an exported lesson: its title in lower case, words joined by '-'. */
export function lessonFileName(lesson: Lesson): string {
  const stem = lesson.title.toLowerCase().normalize('NFKD').replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '').slice(0, MAX_LESSON_FILE_STEM);
  return `${stem === '' ? 'lesson' : stem}.lesson.json`;
}

export function exportLesson(doc: Document, lesson: Lesson): void {
  downloadText(doc, lessonJson(lesson), lessonFileName(lesson), 'application/json');
}

/** A hidden file input for Import lesson: a valid lesson opens at its first step; anything else is refused, changing nothing. */
export function createLessonImport(parent: HTMLElement, dispatch: Dispatch): () => void {
  const doc = parent.ownerDocument;
  const input = doc.createElement('input');
  input.type = 'file';
  input.accept = '.json,application/json';
  input.hidden = true;
  input.tabIndex = -1;
  input.setAttribute('aria-hidden', 'true');
  input.className = 'course-import-input';
  parent.append(input);
  input.addEventListener('change', () => {
    const file = input.files?.[0];
    input.value = '';
    if (file === undefined) return;
    const name = `'${file.name}'`;
    if (file.size > MAX_LESSON_FILE_BYTES) {
      return dispatch({ type: 'notices/notify', kind: 'error', text: t('course.importFailed', { file: name, reason: t('course.fileTooLarge', { size: file.size, max: MAX_LESSON_FILE_BYTES }) }) });
    }
    file.text().then(
      (text) => {
        const read = readLessonText(text);
        if (!read.ok) return dispatch({ type: 'notices/notify', kind: 'error', text: t('course.importFailed', { file: name, reason: clause(read.error) }) });
        dispatch({ type: 'course/loaded', lesson: read.lesson, ref: null, step: 0, open: true });
        dispatch({ type: 'notices/notify', kind: 'info', text: t('course.imported', { title: `'${read.lesson.title}'`, file: name }) });
      },
      (error: unknown) => dispatch({ type: 'notices/notify', kind: 'error', text: t('course.importFailed', { file: name, reason: error instanceof Error ? error.message : String(error) }) }),
    );
  });
  return () => input.click();
}
