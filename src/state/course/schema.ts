import * as v from 'valibot';
import { issueText, PARSE_CONFIG } from '../messages';
import type { Result } from '../result';
import { checkArgsError } from './checks';
import { MAX_LESSON_CHECKS as MAX_CHECKS, MAX_LESSON_FILE_BYTES, MAX_LESSON_HINTS as MAX_HINTS, MAX_LESSON_STEPS as MAX_STEPS, MAX_LESSON_TEXT as MAX_TEXT, MAX_LESSON_TITLE as MAX_TITLE } from '../../core/budgets';
import { LESSON_FORMAT, type Lesson } from './lesson';
import { stepStateError } from './stepState';

const text = (name: string, max: number) =>
  v.pipe(v.string(`${name} must be text`), v.maxLength(max, (issue) => `${name} is ${issue.received} characters long; at most ${max}`));

const keysMessage = (what: string, keys: string) => (issue: v.BaseIssue<unknown>): string => {
  if (issue.expected === 'never') return `unknown key '${String(issue.input)}' in ${what} (expected ${keys})`;
  const key = issue.path?.[issue.path.length - 1]?.key;
  if (key !== undefined && issue.input === undefined) return `${String(key)} is missing`;
  return `${what} must be an object`;
};

const checkSchema = v.pipe(
  v.strictObject({
    check: v.string('check must be the name of a check'),
    args: v.optional(v.record(v.string(), v.union([v.pipe(v.number(), v.finite()), v.string()], 'an argument must be a number or text'), 'args must be an object')),
  }, keysMessage('a check', 'check, args')),
  v.rawCheck(({ dataset, addIssue }) => {
    if (!dataset.typed) return;
    const error = checkArgsError(dataset.value);
    if (error !== null) addIssue({ message: error });
  }),
);

const taskSchema = v.strictObject({
  text: text('the task', MAX_TEXT),
  checks: v.pipe(
    v.array(checkSchema, 'checks must be a list'),
    v.minLength(1, 'a task needs at least one check'),
    v.maxLength(MAX_CHECKS, (issue) => `a task has ${issue.received} checks; at most ${MAX_CHECKS}`),
  ),
  hints: v.pipe(v.array(text('a hint', MAX_TEXT), 'hints must be a list of texts'), v.maxLength(MAX_HINTS, (issue) => `a task has ${issue.received} hints; at most ${MAX_HINTS}`)),
}, keysMessage('a task', 'text, checks, hints'));

const stepSchema = v.strictObject({
  title: text('the title', MAX_TITLE),
  text: text('the text', MAX_TEXT),
  cite: v.optional(text('cite', MAX_TITLE)),
  state: v.pipe(
    v.string('state must be a link such as family=…&pts=…'),
    v.rawCheck(({ dataset, addIssue }) => {
      if (!dataset.typed) return;
      const error = stepStateError(dataset.value);
      if (error !== null) addIssue({ message: error });
    }),
  ),
  task: v.optional(taskSchema),
}, keysMessage('a step', 'title, text, cite, state, task'));

/** A lesson as a file or a link holds it (docs/lessons.md). */
export const lessonSchema = v.strictObject({
  format: v.literal(LESSON_FORMAT, (issue) => `format must be '${LESSON_FORMAT}', got ${issue.received}`),
  title: text('the lesson title', MAX_TITLE),
  summary: v.optional(text('summary', MAX_TEXT)),
  steps: v.pipe(
    v.array(stepSchema, 'steps must be a list'),
    v.minLength(1, 'a lesson needs at least one step'),
    v.maxLength(MAX_STEPS, (issue) => `a lesson has ${issue.received} steps; at most ${MAX_STEPS}`),
  ),
}, keysMessage('a lesson', 'format, title, summary, steps'));

/** A lesson read from parsed JSON, or the first thing wrong with it, where it is ("steps[2].state: …"). */
export function validateLesson(value: unknown): Result<{ readonly lesson: Lesson }> {
  const parsed = v.safeParse(lessonSchema, value, PARSE_CONFIG);
  if (!parsed.success) return { ok: false, error: issueText(parsed.issues) };
  return { ok: true, lesson: parsed.output as Lesson };
}

/** A lesson read from the text of a file. */
export function readLessonText(textValue: string): Result<{ readonly lesson: Lesson }> {
  if (textValue.length > MAX_LESSON_FILE_BYTES) return { ok: false, error: `the file is ${textValue.length} characters long; a lesson is at most ${MAX_LESSON_FILE_BYTES}` };
  let value: unknown;
  try {
    value = JSON.parse(textValue);
  } catch (error) {
    return { ok: false, error: `the file is not JSON (${error instanceof Error ? error.message : String(error)})` };
  }
  return validateLesson(value);
}

/** The lesson as the text of a file: the keys in the documented order, two spaces of indent. */
export function lessonJson(lesson: Lesson): string {
  return `${JSON.stringify(lesson, null, 2)}\n`;
}
