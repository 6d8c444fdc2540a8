import { MAX_LESSON_CHECKS } from '../../core/budgets';
import { t } from '../../i18n/catalog';
import { CHECK_NAMES, CHECKS, checkArgsError, describeCheck } from '../../state/course/checks';
import type { CheckSpec } from '../../state/course/lesson';
import { appendElement, labelFor, setValue, textButton, uniqueId } from '../dom';

/** The first check's choice that means "this step has no task". */
export const NO_TASK = '';

/** Arguments a newly chosen check starts with: values a lecturer then edits. */
export function placeholderArgs(name: string): Record<string, number | string> {
  const args: Record<string, number | string> = {};
  for (const [arg, kind] of Object.entries(CHECKS[name]?.args ?? {})) {
    args[arg] = kind === 'text' ? (arg === 'param' ? 'h' : arg === 'fig' ? 'pitolli-4' : '') : arg === 'max' && name === 'param-range' ? 1 : arg === 'r' ? 1 : arg === 'count' ? 5 : arg === 'length' ? 3 : arg === 'max' ? 2 : 0;
  }
  return args;
}

export interface CheckListEvents {
  /** The task's checks after an edit; an empty list (the first check set to No task) removes the task. */
  readonly change: (checks: readonly CheckSpec[]) => void;
}

/** Row k's label: the first row keeps the plain names ("Check", "Argument min"), the others say which check. */
const rowLabel = (text: string, index: number): string => (index === 0 ? text : t('course.ofCheck', { what: text, k: index + 1 }));

/**
 * Every check of a task, each a row: the check (the first row's list also offers No task), its arguments, and
 * Remove check; Add check appends one, up to the budget. All must hold for the task to be done. The rows are
 * rebuilt when the checks' names change, and otherwise only their values, so that the field being typed in keeps its text.
 */
export function createCheckList(parent: HTMLElement, events: CheckListEvents): { render(checks: readonly CheckSpec[] | null): void } {
  const doc = parent.ownerDocument;
  const box = appendElement('div', parent, 'course-checks');
  const rows = appendElement('div', box, 'course-check-rows');
  let checks: readonly CheckSpec[] = [];
  let hasTask = false;
  const add = textButton(box, t('course.addCheck'), 'course-add-check', () => {
    if (checks.length >= MAX_LESSON_CHECKS) return;
    change([...checks, { check: 'curve-convex' }]);
  });
  add.title = t('course.addCheck.title');

  // The list as sent, until the next render brings the state's: a second edit before it builds on the first.
  const change = (next: readonly CheckSpec[]): void => {
    checks = next;
    events.change(next);
  };
  const replace = (index: number, spec: CheckSpec): void => change(checks.map((c, i) => (i === index ? spec : c)));

  function row(index: number, spec: CheckSpec | undefined): void {
    const group = appendElement('div', rows, 'course-check');
    group.setAttribute('role', 'group');
    group.setAttribute('aria-label', t('course.checkN', { k: index + 1 }));
    const select = doc.createElement('select');
    select.id = uniqueId('course-check');
    const wrap = appendElement('div', group, 'course-field course-field-check');
    wrap.append(labelFor(select, rowLabel(t('course.checkLabel'), index)), select);
    const choices: [string, string][] = CHECK_NAMES.map((name) => [name, `${name}: ${describeCheck({ check: name, args: placeholderArgs(name) })}`]);
    if (index === 0) choices.unshift([NO_TASK, t('course.noTask')]);
    for (const [value, label] of choices) appendElement('option', select, undefined, label).value = value;
    setValue(select, spec?.check ?? NO_TASK);
    select.addEventListener('change', () => {
      if (select.value === NO_TASK) return change([]);
      const next: CheckSpec = { check: select.value, args: placeholderArgs(select.value) };
      if (spec === undefined) change([next]);
      else replace(index, next);
    });
    if (spec === undefined) return;
    const args = appendElement('div', group, 'course-args');
    for (const [name, kind] of Object.entries(CHECKS[spec.check]?.args ?? {})) {
      const argWrap = appendElement('div', args, `course-field course-arg-${name}`);
      const input = doc.createElement('input');
      input.id = uniqueId(`course-arg-${name}`);
      input.dataset.arg = name;
      if (kind !== 'text') input.inputMode = 'decimal';
      argWrap.append(labelFor(input, rowLabel(t('course.argument', { name }), index)), input);
      input.addEventListener('change', () => {
        const now = checks[index];
        if (now === undefined) return;
        const value = kind === 'text' ? input.value.trim() : input.value.trim() === '' ? NaN : Number(input.value);
        const next: CheckSpec = { ...now, args: { ...now.args, [name]: value } };
        // A value the check cannot take stays in the field, marked, and leaves the lesson as it was.
        const invalid = (typeof value === 'number' && !Number.isFinite(value)) || checkArgsError(next) !== null;
        input.toggleAttribute('aria-invalid', invalid);
        if (!invalid) replace(index, next);
      });
    }
    if (checks.length > 1) {
      const remove = textButton(group, t('course.removeCheck'), 'course-remove-check', () => change(checks.filter((_, i) => i !== index)));
      remove.setAttribute('aria-label', t('course.removeCheckN', { k: index + 1 }));
    }
  }

  let shape = '';
  return {
    render(next) {
      hasTask = next !== null;
      checks = next ?? [];
      const nextShape = hasTask ? checks.map((c) => c.check).join('|') : '-';
      if (nextShape !== shape) {
        shape = nextShape;
        // The focus stays in the row it was in (or the last one, when that row went), on its check.
        const active = doc.activeElement;
        const focusedRow = active !== null && rows.contains(active) ? [...rows.children].findIndex((group) => group.contains(active)) : -1;
        rows.replaceChildren();
        if (!hasTask) row(0, undefined);
        else checks.forEach((spec, index) => row(index, spec));
        if (focusedRow >= 0) (rows.children[Math.min(focusedRow, rows.children.length - 1)]?.querySelector('select'))?.focus();
      }
      rows.querySelectorAll<HTMLElement>('.course-check').forEach((group, index) => {
        const spec = checks[index];
        for (const input of group.querySelectorAll<HTMLInputElement>('input')) {
          if (doc.activeElement !== input && !input.hasAttribute('aria-invalid')) setValue(input, String(spec?.args?.[input.dataset.arg!] ?? ''));
        }
      });
      add.hidden = !hasTask;
      add.disabled = checks.length >= MAX_LESSON_CHECKS;
    },
  };
}
