import { t } from '../../i18n/catalog';
import { MAX_LESSON_HINTS } from '../../core/budgets';
import { describeCheck } from '../../state/course/checks';
import type { LessonStep, LessonTask } from '../../state/course/lesson';
import type { StepPatch } from '../../state/course/course';
import { appendElement, labelFor, uniqueId } from '../dom';
import { createCheckList } from './checkList';
import type { Dispatch } from '../view';
import { renderMarkdown } from './markdown';

function field<K extends 'input' | 'textarea'>(parent: HTMLElement, tag: K, label: string, className: string): HTMLElementTagNameMap[K] {
  const wrap = appendElement('div', parent, `course-field ${className}`);
  const control = parent.ownerDocument.createElement(tag);
  control.id = uniqueId(className);
  wrap.append(labelFor(control, label), control);
  return control;
}

/**
 * The form of the step shown, edited in place: its title, the section it teaches, its text, and its task (a text,
 * every one of its checks with its arguments (checkList.ts), hints one per line), with a preview of text and task
 * as the player shows them. Every edit is an action; the form is redrawn from the state and keeps the field being typed in.
 */
export function createStepForm(parent: HTMLElement, dispatch: Dispatch, index: () => number): { render(step: LessonStep | null): void } {
  const doc = parent.ownerDocument;
  const form = appendElement('div', parent, 'course-step-form');
  const edit = (patch: StepPatch): void => dispatch({ type: 'course/editStep', index: index(), patch });
  const title = field(form, 'input', t('course.stepTitle'), 'course-field-title');
  const cite = field(form, 'input', t('course.stepCite'), 'course-field-cite');
  const text = field(form, 'textarea', t('course.stepText'), 'course-field-text');
  text.rows = 4;
  appendElement('p', form, 'course-help', t('course.markdownHelp'));
  const checkList = createCheckList(form, {
    change: (checks) => (checks.length === 0 ? edit({ removeTask: true }) : withTask({ checks })),
  });
  const taskText = field(form, 'textarea', t('course.taskText'), 'course-field-task');
  taskText.rows = 2;
  const hints = field(form, 'textarea', t('course.hints'), 'course-field-hints');
  hints.rows = 2;
  const previewHeading = appendElement('h3', form, 'course-preview-heading', t('course.preview'));
  const preview = appendElement('div', form, 'course-preview');
  previewHeading.id = uniqueId('course-preview');
  preview.setAttribute('role', 'region');
  preview.setAttribute('aria-labelledby', previewHeading.id);

  // Only the task's fields edited: the step drawn last may be older than the state when the edit lands.
  const withTask = (patch: Partial<LessonTask>): void => edit({ taskPatch: patch });
  title.addEventListener('input', () => edit({ title: title.value }));
  cite.addEventListener('input', () => edit(cite.value.trim() === '' ? { cite: '' } : { cite: cite.value }));
  text.addEventListener('input', () => edit({ text: text.value }));
  taskText.addEventListener('input', () => withTask({ text: taskText.value }));
  hints.addEventListener('input', () => withTask({ hints: hints.value.split('\n').filter((line) => line.trim() !== '').slice(0, MAX_LESSON_HINTS) }));
  const keep = (control: HTMLInputElement | HTMLTextAreaElement, value: string): void => {
    if (doc.activeElement !== control && control.value !== value) control.value = value;
  };
  let previewed: LessonStep | null = null;

  return {
    render(next) {
      form.hidden = next === null;
      if (next === null) return;
      keep(title, next.title);
      keep(cite, next.cite ?? '');
      keep(text, next.text);
      checkList.render(next.task?.checks ?? null);
      for (const control of [taskText, hints]) control.disabled = next.task === undefined;
      keep(taskText, next.task?.text ?? '');
      if (doc.activeElement !== hints) keep(hints, (next.task?.hints ?? []).join('\n'));
      if (previewed === next) return;
      previewed = next;
      const nodes = renderMarkdown(doc, next.text);
      if (next.task !== undefined) {
        const heading = doc.createElement('h4');
        heading.textContent = t('course.task');
        nodes.push(heading, ...renderMarkdown(doc, next.task.text));
        const list = doc.createElement('ul');
        for (const spec of next.task.checks) appendElement('li', list, undefined, describeCheck(spec));
        nodes.push(list);
      }
      preview.replaceChildren(...nodes);
    },
  };
}
