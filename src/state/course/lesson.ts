/*
 * A lesson is data: an ordered list of steps, each a title, a short text (a small Markdown subset with inline
 * maths), the state it opens and, optionally, a task with a computed check and hints. The state a step opens is
 * written in the share link's own vocabulary (design keys and view keys, without '#'), so that a lesson is read by
 * the one link parser and changes with links, never apart from them. docs/lessons.md describes the format.
 */

/** The format's name and version, the first key of a lesson file. */
export const LESSON_FORMAT = 'ripplet-lesson/1';

/** One named predicate of the documented list (checks.ts), with its arguments. */
export interface CheckSpec {
  readonly check: string;
  /** The arguments the check takes (a parameter's name, a range, a count). */
  readonly args?: Readonly<Record<string, number | string>>;
}

export interface LessonTask {
  /** What the student is asked to do, in the lesson's Markdown subset. */
  readonly text: string;
  /** All of these must hold for the task to be done. */
  readonly checks: readonly CheckSpec[];
  readonly hints: readonly string[];
}

export interface LessonStep {
  readonly title: string;
  readonly text: string;
  /** The paper and section the step teaches ("Pitolli §3, Fig. 4"); shown under the title. */
  readonly cite?: string;
  /** The state the step opens: a share link without '#' (family=…&h=…&pts=…&fig=…&present=1). */
  readonly state: string;
  readonly task?: LessonTask;
}

export interface Lesson {
  readonly format: typeof LESSON_FORMAT;
  readonly title: string;
  /** A short line for the list of lessons. */
  readonly summary?: string;
  readonly steps: readonly LessonStep[];
}

/** Where the lesson shown came from, which is what the link's lesson= key holds. */
export type LessonRef = { readonly kind: 'builtin'; readonly id: string } | { readonly kind: 'packed'; readonly text: string };

export const sameRef = (a: LessonRef | null, b: LessonRef | null): boolean =>
  a === b || (a !== null && b !== null && a.kind === b.kind && (a.kind === 'builtin' ? a.id === (b as typeof a).id : a.text === (b as typeof a).text));
