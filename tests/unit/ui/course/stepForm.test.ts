import { afterEach, describe, expect, test } from 'vitest';
import { MAX_LESSON_CHECKS, MAX_LESSON_HINTS } from '../../../../src/core/budgets';
import { packLesson, unpackLesson } from '../../../../src/state/course/codec';
import { installLessonReducer } from '../../../../src/state/course/course';
import { reduceLessons } from '../../../../src/state/course/lessonReducer';
import type { LessonTask } from '../../../../src/state/course/lesson';
import { validateLesson } from '../../../../src/state/course/schema';
import { createLessonEditor } from '../../../../src/ui/course/lessonEditor';
import { mount, typeInto, unmount, type Mounted } from '../mount';

// The lessons' chunk hands the store this reducer as it arrives (ui/course/courseChunk.ts).
installLessonReducer(reduceLessons);
afterEach(unmount);

/** The control a label names, as a person finds it: by the label's text. */
function control<T extends HTMLElement = HTMLInputElement>(root: HTMLElement, label: string): T {
  const found = [...root.querySelectorAll('label')].filter((l) => l.textContent === label);
  expect(found, `one control labelled '${label}'`).toHaveLength(1);
  return root.ownerDocument.getElementById(found[0]!.htmlFor) as T;
}

function choose(select: HTMLSelectElement, value: string): void {
  select.value = value;
  select.dispatchEvent(new Event('change', { bubbles: true }));
}

function button(root: HTMLElement, name: string): HTMLButtonElement {
  const found = [...root.querySelectorAll('button')].filter((b) => (b.getAttribute('aria-label') ?? b.textContent) === name);
  expect(found, `one button '${name}'`).toHaveLength(1);
  return found[0]!;
}

/** The lesson editor on a new lesson with one recorded step. */
function editorWithStep(): Mounted {
  const mounted = mount((root, dispatch) => createLessonEditor(root, { dispatch, getState: () => mounted.store.getState() }));
  mounted.store.dispatch({ type: 'course/new', title: 'Checks' });
  mounted.store.dispatch({ type: 'course/addStep', title: 'Step 1' });
  return mounted;
}
const task = (m: Mounted): LessonTask | undefined => m.store.getState().course.lesson?.steps[0]?.task;

describe('the step form edits every check of a task', () => {
  test('a task gets several checks, each with its own arguments; one is removed; No task removes the task', () => {
    const m = editorWithStep();
    expect(task(m)).toBeUndefined();
    expect(button(m.root, 'Add check').hidden).toBe(true);

    choose(control<HTMLSelectElement>(m.root, 'Check'), 'param-range');
    typeInto(control(m.root, 'Argument min'), '0.2');
    typeInto(control(m.root, 'Argument max'), '0.3');
    expect(task(m)?.checks).toEqual([{ check: 'param-range', args: { param: 'h', min: 0.2, max: 0.3 } }]);

    button(m.root, 'Add check').click();
    choose(control<HTMLSelectElement>(m.root, 'Check (check 2)'), 'phi-smooth');
    typeInto(control(m.root, 'Argument r (check 2)'), '2');
    button(m.root, 'Add check').click();
    choose(control<HTMLSelectElement>(m.root, 'Check (check 3)'), 'line-crossings');
    typeInto(control(m.root, 'Argument max (check 3)'), '4');
    // The first check's fields keep their values while the others are edited.
    expect(control(m.root, 'Argument min').value).toBe('0.2');
    expect(task(m)?.checks).toEqual([
      { check: 'param-range', args: { param: 'h', min: 0.2, max: 0.3 } },
      { check: 'phi-smooth', args: { r: 2 } },
      { check: 'line-crossings', args: { max: 4 } },
    ]);

    button(m.root, 'Remove check 2').click();
    expect(task(m)?.checks).toEqual([
      { check: 'param-range', args: { param: 'h', min: 0.2, max: 0.3 } },
      { check: 'line-crossings', args: { max: 4 } },
    ]);
    expect(control(m.root, 'Argument max (check 2)').value).toBe('4');

    choose(control<HTMLSelectElement>(m.root, 'Check'), '');
    expect(task(m)).toBeUndefined();
  });

  test('Add check stops at the budget; a value a check cannot take is marked and changes nothing', () => {
    const m = editorWithStep();
    choose(control<HTMLSelectElement>(m.root, 'Check'), 'line-crossings');
    for (let k = 1; k < MAX_LESSON_CHECKS; k++) button(m.root, 'Add check').click();
    expect(task(m)?.checks).toHaveLength(MAX_LESSON_CHECKS);
    expect(button(m.root, 'Add check').disabled).toBe(true);

    const before = task(m);
    const count = control(m.root, 'Argument max');
    typeInto(count, '2.5');
    expect(count.getAttribute('aria-invalid')).not.toBeNull();
    typeInto(count, '');
    expect(task(m)).toBe(before);
    typeInto(count, '3');
    expect(count.getAttribute('aria-invalid')).toBeNull();
    expect(task(m)?.checks[0]).toEqual({ check: 'line-crossings', args: { max: 3 } });
  });

  test('several hints, one per line, up to the budget; the lesson written is valid and survives its link', async () => {
    const m = editorWithStep();
    choose(control<HTMLSelectElement>(m.root, 'Check'), 'param-range');
    button(m.root, 'Add check').click();
    choose(control<HTMLSelectElement>(m.root, 'Check (check 2)'), 'curve-convex');
    typeInto(control(m.root, 'Task'), 'Make it *convex* with $h$ small.');
    const lines = Array.from({ length: MAX_LESSON_HINTS + 2 }, (_, i) => `Hint number ${i + 1}`);
    const hints = control<HTMLTextAreaElement>(m.root, 'Hints, one per line');
    hints.value = `${lines[0]}\n\n${lines.slice(1).join('\n')}`;
    hints.dispatchEvent(new Event('input', { bubbles: true }));
    expect(task(m)?.hints).toEqual(lines.slice(0, MAX_LESSON_HINTS));

    const lesson = m.store.getState().course.lesson!;
    expect(validateLesson(JSON.parse(JSON.stringify(lesson)))).toEqual({ ok: true, lesson });
    const back = await unpackLesson(await packLesson(lesson));
    expect(back).toEqual({ ok: true, lesson });
  });
});

describe('edits sent before the form is drawn again', () => {
  // The editor is a panel, drawn in idle time: a person (or a test) may type in three fields before it is.
  test('each holds: two arguments of a check, then the task text, with no drawing between them', () => {
    let hold = false;
    const mounted = mount((root, dispatch) => {
      const view = createLessonEditor(root, { dispatch, getState: () => mounted.store.getState() });
      return { render: (state, frame) => (hold ? undefined : view.render(state, frame)) };
    });
    mounted.store.dispatch({ type: 'course/new', title: 'Checks' });
    mounted.store.dispatch({ type: 'course/addStep', title: 'Step 1' });
    choose(control<HTMLSelectElement>(mounted.root, 'Check'), 'param-range');
    hold = true;
    typeInto(control(mounted.root, 'Argument min'), '0.2');
    typeInto(control(mounted.root, 'Argument max'), '0.3');
    const text = control<HTMLTextAreaElement>(mounted.root, 'Task');
    text.value = 'Keep h near a quarter.';
    text.dispatchEvent(new Event('input', { bubbles: true }));
    hold = false;
    mounted.render();
    expect(task(mounted)).toMatchObject({ text: 'Keep h near a quarter.', checks: [{ check: 'param-range', args: { param: 'h', min: 0.2, max: 0.3 } }] });
  });
});
