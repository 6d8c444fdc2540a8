import { afterEach, describe, expect, it } from 'vitest';
import { activateLocale } from '../../../../../src/i18n/locales';
import { BUILTIN_LESSONS } from '../../../../../src/state/course/builtin/index';
import { builtinLesson } from '../../../../../src/state/course/builtin/local';
import { BUILTIN_LESSON_IDS } from '../../../../../src/state/course/builtinIds';
import { validateLesson } from '../../../../../src/state/course/schema';

afterEach(() => activateLocale('en'));

describe('a built-in lesson in the page’s language', () => {
  it('is the lesson itself in English', async () => {
    await activateLocale('en');
    for (const id of BUILTIN_LESSON_IDS) expect(builtinLesson(id)).toEqual(BUILTIN_LESSONS[id]);
  });

  it('is translated in Italian, with the same states, checks and cites, and is still a valid lesson', async () => {
    await activateLocale('it');
    const lesson = builtinLesson('h-and-phi');
    expect(lesson.title).toBe('Che cosa fa h a una curva e a φ');
    expect(lesson.steps[0]!.task!.hints[1]).toBe('Scrivi 0,25 nel campo di h e premi Invio.');
    for (const tag of ['it', 'es', 'fr'] as const) {
      await activateLocale(tag);
      for (const id of BUILTIN_LESSON_IDS) {
        const local = builtinLesson(id);
        const english = BUILTIN_LESSONS[id];
        expect(local.steps.map((step) => [step.state, step.cite, step.task?.checks])).toEqual(english.steps.map((step) => [step.state, step.cite, step.task?.checks]));
        expect(validateLesson(local), `${tag} ${id}`).toMatchObject({ ok: true });
      }
    }
  });
});
