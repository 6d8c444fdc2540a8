import * as v from 'valibot';
import { issueText, PARSE_CONFIG } from '../messages';
import type { Result } from '../result';
import { checkArgsError } from './checks';
import { MAX_LESSON_CHECKS as MAX_CHECKS, MAX_LESSON_FILE_BYTES, MAX_LESSON_HINTS as MAX_HINTS, MAX_LESSON_STEPS as MAX_STEPS, MAX_LESSON_TEXT as MAX_TEXT, MAX_LESSON_TITLE as MAX_TITLE } from '../../core/budgets';
import { LESSON_FORMAT, type Lesson } from './lesson';
import { stepStateError } from './stepState';
import { t } from '../../i18n/catalog';
import { jsonErrorDetail } from '../../i18n/jsonErrors';

// The words are read when a lesson is checked, not when this module loads: the locale's catalog is active by then.
type Name = () => string;
const own = (name: string): Name => () => name;

const text = (name: Name, max: number) =>
  v.pipe(v.string(() => t('errors.schema.text', { name: name() })), v.maxLength(max, (issue) => t('refuse.lesson.tooLong', { name: name(), length: issue.received, max: String(max) })));

const keysMessage = (what: Name, keys: string) => (issue: v.BaseIssue<unknown>): string => {
  if (issue.expected === 'never') return t('valid.unknownKeyIn', { key: String(issue.input), what: what(), keys });
  const key = issue.path?.[issue.path.length - 1]?.key;
  if (key !== undefined && issue.input === undefined) return t('valid.keyMissing', { key: String(key) });
  return t('valid.mustBeObject', { what: what() });
};

const checkSchema = v.pipe(
  v.strictObject({
    check: v.string(() => t('refuse.lesson.checkName')),
    args: v.optional(v.record(v.string(), v.union([v.pipe(v.number(), v.finite()), v.string()], () => t('refuse.lesson.argument')), () => t('refuse.lesson.args'))),
  }, keysMessage(() => t('refuse.lesson.aCheck'), 'check, args')),
  v.rawCheck(({ dataset, addIssue }) => {
    if (!dataset.typed) return;
    const error = checkArgsError(dataset.value);
    if (error !== null) addIssue({ message: error });
  }),
);

const taskSchema = v.strictObject({
  text: text(() => t('refuse.lesson.theTask'), MAX_TEXT),
  checks: v.pipe(
    v.array(checkSchema, () => t('refuse.lesson.checksList')),
    v.minLength(1, () => t('refuse.lesson.oneCheck')),
    v.maxLength(MAX_CHECKS, (issue) => t('refuse.lesson.tooManyChecks', { count: issue.received, max: String(MAX_CHECKS) })),
  ),
  hints: v.pipe(v.array(text(() => t('refuse.lesson.aHint'), MAX_TEXT), () => t('refuse.lesson.hintsList')), v.maxLength(MAX_HINTS, (issue) => t('refuse.lesson.tooManyHints', { count: issue.received, max: String(MAX_HINTS) }))),
}, keysMessage(() => t('refuse.lesson.aTask'), 'text, checks, hints'));

const stepSchema = v.strictObject({
  title: text(() => t('refuse.lesson.theTitle'), MAX_TITLE),
  text: text(() => t('refuse.lesson.theText'), MAX_TEXT),
  cite: v.optional(text(own('cite'), MAX_TITLE)),
  state: v.pipe(
    v.string(() => t('refuse.lesson.state')),
    v.rawCheck(({ dataset, addIssue }) => {
      if (!dataset.typed) return;
      const error = stepStateError(dataset.value);
      if (error !== null) addIssue({ message: error });
    }),
  ),
  task: v.optional(taskSchema),
}, keysMessage(() => t('refuse.lesson.aStep'), 'title, text, cite, state, task'));

/** A lesson as a file or a link holds it (docs/lessons.md). */
export const lessonSchema = v.strictObject({
  format: v.literal(LESSON_FORMAT, (issue) => t('refuse.lesson.format', { format: LESSON_FORMAT, received: issue.received })),
  title: text(() => t('refuse.lesson.theLessonTitle'), MAX_TITLE),
  summary: v.optional(text(own('summary'), MAX_TEXT)),
  steps: v.pipe(
    v.array(stepSchema, () => t('refuse.lesson.stepsList')),
    v.minLength(1, () => t('refuse.lesson.oneStep')),
    v.maxLength(MAX_STEPS, (issue) => t('refuse.lesson.tooManySteps', { count: issue.received, max: String(MAX_STEPS) })),
  ),
}, keysMessage(() => t('refuse.lesson.aLesson'), 'format, title, summary, steps'));

/** A lesson read from parsed JSON, or the first thing wrong with it, where it is ("steps[2].state: …"). */
export function validateLesson(value: unknown): Result<{ readonly lesson: Lesson }> {
  const parsed = v.safeParse(lessonSchema, value, PARSE_CONFIG);
  if (!parsed.success) return { ok: false, error: issueText(parsed.issues) };
  return { ok: true, lesson: parsed.output as Lesson };
}

/** A lesson read from the text of a file. */
export function readLessonText(textValue: string): Result<{ readonly lesson: Lesson }> {
  if (textValue.length > MAX_LESSON_FILE_BYTES) return { ok: false, error: t('refuse.lesson.fileTooLong', { length: String(textValue.length), max: String(MAX_LESSON_FILE_BYTES) }) };
  let value: unknown;
  try {
    value = JSON.parse(textValue);
  } catch (error) {
    const detail = jsonErrorDetail(error, textValue);
    return { ok: false, error: detail === '' ? t('refuse.lesson.notJsonBare') : t('refuse.lesson.notJson', { detail }) };
  }
  return validateLesson(value);
}

/** The lesson as the text of a file: the keys in the documented order, two spaces of indent. */
export function lessonJson(lesson: Lesson): string {
  return `${JSON.stringify(lesson, null, 2)}\n`;
}
