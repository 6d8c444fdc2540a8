import { t } from '../../i18n/catalog';
import { sameRef, type Lesson, type LessonRef } from '../../state/course/lesson';
import { clause } from '../../state/messages';
import type { Store } from '../../state/store';
import type { Result } from '../../state/result';
import { courseChunk } from '../lazy/chunks';
import type { Dispatch } from '../view';

/** Whether a link holds a design of its own: else (lesson= and step= alone) the step's state is opened. */
export const linkHasDesign = (hash: string): boolean => /(^|[#&])(family|fig)=/.test(hash);

/**
 * What the lesson keys need beyond the reducer: a lesson a link names (course.request) is loaded, a built-in one from
 * the lessons' chunk, a packed one unpacked; a lesson being written is packed again after each change, so that the
 * address bar carries it (a lesson too long for a link is left out of it). Everything here is asynchronous: it
 * dispatches when its promise settles, never from inside a store listener.
 */
export function connectCourse(page: Window, store: Store, dispatch: Dispatch): { readonly ready: () => Promise<void> | null } {
  let asked: LessonRef | null = null;
  let packing: Lesson | null = null;
  let settle: (() => void) | null = null;
  let waiting: Promise<void> | null = null;
  const settled = (): void => {
    settle?.();
    settle = null;
    waiting = null;
  };

  const check = (): void => {
    const { course } = store.getState();
    const request = course.request;
    if (request !== null && !sameRef(request.ref, asked)) {
      asked = request.ref;
      const open = !linkHasDesign(page.location.hash);
      void courseChunk.load().then(
        (module) => module.loadLesson(request.ref),
        (error: unknown): Result<{ lesson: Lesson }> => ({ ok: false, error: error instanceof Error ? error.message : String(error) }),
      ).then((loaded) => {
        const now = store.getState().course.request;
        asked = null;
        if (now === null || !sameRef(now.ref, request.ref)) return settled();
        if (loaded.ok) dispatch({ type: 'course/loaded', lesson: loaded.lesson, ref: request.ref, step: now.step, open });
        else dispatch({ type: 'course/failed', error: t('course.damaged', { reason: clause(loaded.error) }) });
        settled();
      });
    }
    if (request === null && asked === null) settled();
    const { lesson, ref } = course;
    if (lesson !== null && ref === null && lesson.steps.length > 0 && lesson !== packing) {
      packing = lesson;
      void courseChunk.load().then((module) => module.packForLink(lesson)).then(
        (text) => dispatch({ type: 'course/packed', lesson, text }),
        () => {},
      );
    }
  };
  store.subscribe(check);
  check();
  return {
    // The first paint waits for a lesson the start link names, so that a reload at step 3 shows step 3 at once.
    ready() {
      if (store.getState().course.request === null) return null;
      waiting ??= new Promise<void>((resolve) => {
        settle = resolve;
      });
      return waiting;
    },
  };
}
