import { t } from '../../i18n/catalog';
import { CHECK_NAMES, CHECKS, describeCheck } from '../../state/course/checks';
import type { CheckSpec, LessonStep, LessonTask } from '../../state/course/lesson';
import type { StepPatch } from '../../state/course/course';
import { appendElement, labelFor, setValue, uniqueId } from '../dom';
import type { Dispatch } from '../view';
import { renderMarkdown } from './markdown';

const NO_TASK = '';

function field<K extends 'input' | 'textarea'>(parent: HTMLElement, tag: K, label: string, className: string): HTMLElementTagNameMap[K] {
  const wrap = appendElement('div', parent, `course-field ${className}`);
  const control = parent.ownerDocument.createElement(tag);
  control.id = uniqueId(className);
  wrap.append(labelFor(control, label), control);
  return control;
}

/**
 * The form of the step shown, edited in place: its title, the section it teaches, its text, and its task (a text,
 * a check of the documented list with its arguments, hints one per line), with a preview of text and task as the
 * player shows them. Every edit is an action; the form is redrawn from the state and keeps the field being typed in.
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
  const checkSelect = doc.createElement('select');
  checkSelect.id = uniqueId('course-check');
  const checkField = appendElement('div', form, 'course-field course-field-check');
  checkField.append(labelFor(checkSelect, t('course.checkLabel')), checkSelect);
  for (const [value, label] of [[NO_TASK, t('course.noTask')], ...CHECK_NAMES.map((name) => [name, `${name}: ${describeCheck({ check: name, args: placeholderArgs(name) })}`])]) {
    const option = appendElement('option', checkSelect, undefined, label);
    option.value = value!;
  }
  const args = appendElement('div', form, 'course-args');
  const taskText = field(form, 'textarea', t('course.taskText'), 'course-field-task');
  taskText.rows = 2;
  const hints = field(form, 'textarea', t('course.hints'), 'course-field-hints');
  hints.rows = 2;
  const previewHeading = appendElement('h3', form, 'course-preview-heading', t('course.preview'));
  const preview = appendElement('div', form, 'course-preview');
  previewHeading.id = uniqueId('course-preview');
  preview.setAttribute('role', 'region');
  preview.setAttribute('aria-labelledby', previewHeading.id);

  let step: LessonStep | null = null;
  const task = (): LessonTask | undefined => step?.task;
  const withTask = (patch: Partial<LessonTask>): void => {
    const now = task() ?? { text: '', checks: [{ check: 'curve-convex' }], hints: [] };
    edit({ task: { ...now, ...patch } });
  };
  title.addEventListener('input', () => edit({ title: title.value }));
  cite.addEventListener('input', () => edit(cite.value.trim() === '' ? { cite: '' } : { cite: cite.value }));
  text.addEventListener('input', () => edit({ text: text.value }));
  taskText.addEventListener('input', () => withTask({ text: taskText.value }));
  hints.addEventListener('input', () => withTask({ hints: hints.value.split('\n').filter((line) => line.trim() !== '').slice(0, 5) }));
  checkSelect.addEventListener('change', () => {
    if (checkSelect.value === NO_TASK) return edit({ removeTask: true });
    const spec: CheckSpec = { check: checkSelect.value, args: placeholderArgs(checkSelect.value) };
    withTask({ checks: [spec, ...(task()?.checks.slice(1) ?? [])] });
  });

  let argsFor = '';
  function showArgs(spec: CheckSpec | undefined): void {
    const key = spec === undefined ? '' : spec.check;
    if (key !== argsFor) {
      argsFor = key;
      args.replaceChildren();
      if (spec !== undefined) {
        for (const [name, kind] of Object.entries(CHECKS[spec.check]?.args ?? {})) {
          const input = field(args, 'input', t('course.argument', { name }), `course-arg-${name}`);
          input.dataset.arg = name;
          if (kind !== 'text') input.inputMode = 'decimal';
          input.addEventListener('change', () => {
            const first = task()?.checks[0];
            if (first === undefined) return;
            const value = kind === 'text' ? input.value.trim() : Number(input.value);
            if (kind !== 'text' && !Number.isFinite(value)) return;
            withTask({ checks: [{ ...first, args: { ...first.args, [name]: value } }, ...(task()?.checks.slice(1) ?? [])] });
          });
        }
      }
    }
    for (const input of args.querySelectorAll<HTMLInputElement>('input')) {
      if (doc.activeElement !== input) setValue(input, String(spec?.args?.[input.dataset.arg!] ?? ''));
    }
  }

  const keep = (control: HTMLInputElement | HTMLTextAreaElement, value: string): void => {
    if (doc.activeElement !== control && control.value !== value) control.value = value;
  };
  let previewed: LessonStep | null = null;

  return {
    render(next) {
      step = next;
      form.hidden = next === null;
      if (next === null) return;
      keep(title, next.title);
      keep(cite, next.cite ?? '');
      keep(text, next.text);
      const first = next.task?.checks[0];
      setValue(checkSelect, first?.check ?? NO_TASK);
      showArgs(first);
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

/** Arguments a newly chosen check starts with: values a lecturer then edits. */
function placeholderArgs(name: string): Record<string, number | string> {
  const args: Record<string, number | string> = {};
  for (const [arg, kind] of Object.entries(CHECKS[name]?.args ?? {})) {
    args[arg] = kind === 'text' ? (arg === 'param' ? 'h' : arg === 'fig' ? 'pitolli-4' : '') : arg === 'max' && name === 'param-range' ? 1 : arg === 'r' ? 1 : arg === 'count' ? 5 : arg === 'length' ? 3 : arg === 'max' ? 2 : 0;
  }
  return args;
}

