import { BUILTIN_LESSON_IDS } from '../../state/course/builtinIds';
import { builtinLesson, type BuiltinLessonId } from '../../state/course/builtin/local';
import { MAX_LESSON_LINK as MAX_PACKED_LENGTH } from '../../core/budgets';
import { packLesson, unpackLesson } from '../../state/course/codec';
import type { Lesson, LessonRef } from '../../state/course/lesson';
import { PACKED_PREFIX } from '../../state/course/lessonKeys';
import type { Result } from '../../state/result';
import { t } from '../../i18n/catalog';
import { linkWithHash } from '../toolbar/copyLink';

/** The lesson a link's lesson= names: a built-in one, or the packed one unpacked and validated. */
export async function loadLesson(ref: LessonRef): Promise<Result<{ readonly lesson: Lesson }>> {
  if (ref.kind === 'packed') return unpackLesson(ref.text);
  const lesson = (BUILTIN_LESSON_IDS as readonly string[]).includes(ref.id) ? builtinLesson(ref.id as BuiltinLessonId) : undefined;
  return lesson === undefined ? { ok: false, error: t('course.unknown', { id: `'${ref.id}'` }) } : { ok: true, lesson };
}

/** The packed text of a lesson for the address bar, or null when it is too long for a link. */
export async function packForLink(lesson: Lesson): Promise<string | null> {
  const text = await packLesson(lesson);
  return text.length > MAX_PACKED_LENGTH ? null : text;
}

export type LessonLink = { readonly ok: true; readonly link: string } | { readonly ok: false; readonly tooLong?: number; readonly max: number; readonly error: string };

/** Copy lesson link's link: the first step's state, then the packed lesson and step=1, on this page's address. */
export async function lessonLink(lesson: Lesson, location: Pick<Location, 'href' | 'hash'>): Promise<LessonLink> {
  const first = lesson.steps[0];
  if (first === undefined) return { ok: false, max: MAX_PACKED_LENGTH, error: t('course.noSteps') };
  let text: string;
  try {
    text = await packLesson(lesson);
  } catch (error) {
    return { ok: false, max: MAX_PACKED_LENGTH, error: error instanceof Error ? error.message : String(error) };
  }
  if (text.length > MAX_PACKED_LENGTH) return { ok: false, tooLong: text.length, max: MAX_PACKED_LENGTH, error: 'too long' };
  const [state, present] = splitPresent(first.state);
  return { ok: true, link: linkWithHash(location, `#${state}&lesson=${PACKED_PREFIX}${text}&step=1${present}`) };
}

/** present=1 goes last in a link, as the address bar writes it. */
function splitPresent(state: string): [string, string] {
  const parts = state.split('&');
  const rest = parts.filter((part) => part !== 'present=1');
  return [rest.join('&'), rest.length === parts.length ? '' : '&present=1'];
}
