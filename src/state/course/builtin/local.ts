import { localText } from '../../../i18n/catalog';
import type { BUILTIN_LESSON_IDS } from '../builtinIds';
import type { Lesson } from '../lesson';
import { BUILTIN_LESSONS } from './index';

/*
 * A built-in lesson keeps its English here (builtin/); each locale translates it under lesson.<id>.title,
 * .summary, .<n>.title, .<n>.text, .<n>.task and .<n>.hint<k> (steps and hints from 1), as the papers' figures are
 * translated. A step's cite and state are the papers' references and a link: the same in every language.
 */

export type BuiltinLessonId = (typeof BUILTIN_LESSON_IDS)[number];

type Say = (key: string, english: string) => string;

function lessonIn(id: BuiltinLessonId, say: Say): Lesson {
  const lesson = BUILTIN_LESSONS[id];
  const at = (key: string, english: string): string => say(`lesson.${id}.${key}`, english);
  return {
    ...lesson,
    title: at('title', lesson.title),
    ...(lesson.summary === undefined ? {} : { summary: at('summary', lesson.summary) }),
    steps: lesson.steps.map((step, index) => {
      const n = index + 1;
      const { task } = step;
      return {
        ...step,
        title: at(`${n}.title`, step.title),
        text: at(`${n}.text`, step.text),
        ...(task === undefined ? {} : { task: { ...task, text: at(`${n}.task`, task.text), hints: task.hints.map((hint, k) => at(`${n}.hint${k + 1}`, hint)) } }),
      };
    }),
  };
}

/** The built-in lesson in the page's language (its English where the locale lacks a text). */
export function builtinLesson(id: BuiltinLessonId): Lesson {
  return lessonIn(id, localText);
}

/** Every key a locale translates for a built-in lesson, with its English. */
export function builtinLessonTexts(id: BuiltinLessonId): Readonly<Record<string, string>> {
  const texts: Record<string, string> = {};
  lessonIn(id, (key, english) => {
    texts[key] = english;
    return english;
  });
  return texts;
}
