import { t } from '../../i18n/catalog';
import { defaultDesign } from '../defaults';
import type { ExtraKey } from '../link/extraKey';
import { readError, readOk } from '../link/read';
import { quoted } from '../messages';
import { BUILTIN_LESSON_IDS } from './builtinIds';
import type { LessonRef } from './lesson';

/** The packed form's version: lesson=1.<base64url of the deflate-raw of the lesson's JSON>. */
export const PACKED_PREFIX = '1.';
const PACKED = /^1\.[A-Za-z0-9_-]+$/;

/** lesson=h-and-phi (a built-in lesson) or lesson=1.… (a whole lesson, packed by Copy lesson link). */
export const lessonKey: ExtraKey<LessonRef> = {
  read(text) {
    if ((BUILTIN_LESSON_IDS as readonly string[]).includes(text)) return readOk({ kind: 'builtin', id: text });
    if (PACKED.test(text)) return readOk({ kind: 'packed', text: text.slice(PACKED_PREFIX.length) });
    if (text.startsWith(PACKED_PREFIX)) return readError(t('course.link.packed'));
    return readError(t('course.link.lesson', { ids: BUILTIN_LESSON_IDS.join(', '), got: quoted(text) }));
  },
  write: (ref) => (ref.kind === 'builtin' ? ref.id : `${PACKED_PREFIX}${ref.text}`),
  current: (state) => state.course.request?.ref ?? state.course.ref ?? undefined,
  open: (ref) => ({ actions: [{ type: 'course/request', ref: ref ?? null }] }),
  // lesson= alone: the design is the step's, opened when the lesson is there (the page waits for it).
  design: () => ({ ok: true, design: defaultDesign }),
};

/** step=3: which step of the lesson, from 1. */
export const stepKey: ExtraKey<number> = {
  read(text) {
    const step = /^[1-9][0-9]{0,2}$/.test(text) ? Number(text) : NaN;
    return Number.isInteger(step) ? readOk(step) : readError(t('course.link.step', { got: quoted(text) }));
  },
  write: (step) => String(step),
  current: (state) => (state.course.request !== null ? state.course.request.step + 1 : state.course.lesson !== null && state.course.ref !== null ? state.course.step + 1 : undefined),
  open: (step) => (step === undefined ? { actions: [] } : { actions: [{ type: 'course/at', step: step - 1 }] }),
};
