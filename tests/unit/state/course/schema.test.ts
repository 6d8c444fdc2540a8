import { describe, expect, test } from 'vitest';
import { BUILTIN_LESSONS } from '../../../../src/state/course/builtin/index';
import { BUILTIN_LESSON_IDS } from '../../../../src/state/course/builtinIds';
import { MAX_LESSON_STEPS as MAX_STEPS } from '../../../../src/core/budgets';
import { LESSON_FORMAT } from '../../../../src/state/course/lesson';
import { lessonJson, readLessonText, validateLesson } from '../../../../src/state/course/schema';
import { stepStateError } from '../../../../src/state/course/stepState';

const step = { title: 'One', text: 'Move $h$.', state: 'family=pitolli&h=0.5&N=2&M=3' };
const lesson = { format: LESSON_FORMAT, title: 'T', steps: [step] };

describe('the lesson schema', () => {
  test('accepts a minimal lesson and one with a task', () => {
    expect(validateLesson(lesson).ok).toBe(true);
    const withTask = { ...lesson, steps: [{ ...step, cite: 'Pitolli §3', task: { text: 'Do it', checks: [{ check: 'phi-smooth', args: { r: 1 } }], hints: ['a hint'] } }] };
    expect(validateLesson(withTask)).toEqual({ ok: true, lesson: withTask });
  });

  test.each([
    [{ ...lesson, format: 'ripplet-lesson/2' }, "format must be 'ripplet-lesson/1'"],
    [{ ...lesson, steps: [] }, 'a lesson needs at least one step'],
    [{ ...lesson, steps: Array.from({ length: MAX_STEPS + 1 }, () => step) }, `at most ${MAX_STEPS}`],
    [{ ...lesson, extra: 1 }, "unknown key 'extra' in a lesson"],
    [{ ...lesson, steps: [{ ...step, state: 'family=nope' }] }, 'steps[0].state: unknown family'],
    [{ ...lesson, steps: [{ ...step, state: 'family=pitolli&h=0.5&N=2&M=3&lesson=h-and-phi' }] }, "cannot hold lesson="],
    [{ ...lesson, steps: [{ ...step, state: 'family=pitolli&h=0.5&N=2&M=3&embed=1' }] }, 'embed=1'],
    [{ ...lesson, steps: [{ ...step, task: { text: '', checks: [], hints: [] } }] }, 'a task needs at least one check'],
    [{ ...lesson, steps: [{ ...step, task: { text: '', checks: [{ check: 'is-pretty' }], hints: [] } }] }, "unknown check 'is-pretty'"],
    [{ ...lesson, steps: [{ ...step, task: { text: '', checks: [{ check: 'phi-smooth' }], hints: [] } }] }, 'needs the argument r'],
    [{ ...lesson, steps: [{ ...step, task: { text: '', checks: [{ check: 'phi-smooth', args: { r: 1.5 } }], hints: [] } }] }, 'r must be a whole number'],
    [{ ...lesson, steps: [{ ...step, task: { text: '', checks: [{ check: 'curve-convex', args: { k: 1 } }], hints: [] } }] }, "takes no argument 'k'"],
    [{ ...lesson, steps: [{ ...step, title: 5 }] }, 'steps[0].title: the title must be text'],
  ])('refuses %#: %s', (value, message) => {
    const read = validateLesson(value);
    expect(read.ok).toBe(false);
    if (!read.ok) expect(read.error).toContain(message);
  });

  test('a file round-trips through its JSON text', () => {
    const read = readLessonText(lessonJson(lesson as never));
    expect(read).toEqual({ ok: true, lesson });
    const bad = readLessonText('{"format": ');
    expect(bad.ok).toBe(false);
    if (!bad.ok) expect(bad.error).toMatch(/^the file is not JSON/);
  });
});

describe('the built-in lessons', () => {
  test('are the four the link names, in order', () => {
    expect(Object.keys(BUILTIN_LESSONS)).toEqual([...BUILTIN_LESSON_IDS]);
    expect(BUILTIN_LESSON_IDS).toHaveLength(4);
  });

  test.each(BUILTIN_LESSON_IDS.map((id) => [id]))('%s is valid, cites a section at each step, and has a task with a hint', (id) => {
    const builtin = BUILTIN_LESSONS[id];
    expect(validateLesson(builtin)).toEqual({ ok: true, lesson: builtin });
    for (const s of builtin.steps) {
      expect(s.cite ?? '').toMatch(/(Pitolli|GPP) §\d/);
      expect(stepStateError(s.state)).toBeNull();
    }
    const tasks = builtin.steps.flatMap((s) => (s.task === undefined ? [] : [s.task]));
    expect(tasks.length).toBeGreaterThan(0);
    expect(tasks.every((task) => task.hints.length > 0)).toBe(true);
  });
});

describe('a lesson file refused in Italian', () => {
  const reading = (result: { ok: true } | { ok: false; error: string }): string => (result.ok ? '' : result.error);

  test('names the field and says what is wrong in the catalog’s words', async () => {
    const { activateLocale } = await import('../../../../src/i18n/locales');
    await activateLocale('it');
    try {
      expect(reading(validateLesson({ format: LESSON_FORMAT, title: 'T', steps: [] }))).toBe('steps: una lezione richiede almeno un passo');
      expect(reading(validateLesson({ format: LESSON_FORMAT, title: 7, steps: [] }))).toBe('title: il titolo della lezione deve essere un testo');
      expect(reading(readLessonText('x'.repeat(2 ** 23 + 1)))).toMatch(/^il file è lungo 8388609 caratteri; una lezione ne ha al massimo \d+$/);
    } finally {
      await activateLocale('en');
    }
  });
});
