import { t } from '../../i18n/catalog';
import { sameRef } from '../../state/course/lesson';
import { clause } from '../../state/messages';
import type { Store } from '../../state/store';
import { courseChunk } from '../lazy/chunks';
import type { LinkDeferral } from '../link/linkSync';
import type { Dispatch } from '../view';
import { linkHasDesign } from './courseLink';

/** Whether a link (without '#') carries a packed lesson: it is then opened only once the lesson unpacks. */
export const holdsPackedLesson = (rest: string): boolean => /(^|[#&])lesson=1\./.test(rest);

/**
 * A link with a packed lesson opens whole or not at all: the lesson is unpacked and validated first, and only then
 * are its design and view keys opened (one undo step, like any link). A damaged lesson is refused with a specific
 * message, and the design on screen stays as it was: nothing is lost. A page opened at such a link shows the link's
 * design, if it holds one, without the lesson (the autosaved design is kept in Saved designs, as any link keeps it).
 */
export function createLessonDeferral(page: Window, store: Store, dispatch: Dispatch, startLink: string | null): LinkDeferral & { readonly pending: () => Promise<void> | null } {
  let pending: Promise<void> | null = null;
  let atStart = startLink !== null;
  return {
    ...(startLink === null ? {} : { startLink }),
    pending: () => pending,
    defer(link, open, refuse) {
      const ref = link.extras.lesson;
      if (ref?.kind !== 'packed' || sameRef(ref, store.getState().course.ref)) return false;
      const hasDesign = linkHasDesign(page.location.hash);
      const step = (link.extras.step ?? 1) - 1;
      const start = atStart;
      atStart = false;
      pending = courseChunk.load().then((module) => module.loadLesson(ref)).then(
        (loaded) => {
          if (!loaded.ok) throw new Error(loaded.error);
          dispatch({ type: 'course/loaded', lesson: loaded.lesson, ref, step, open: false });
          open();
          if (!hasDesign) dispatch({ type: 'course/goto', step });
        },
      ).catch((error: unknown) => {
        const reason = clause(error instanceof Error ? error.message : String(error));
        // A page opened at such a link shows the link's own design, without the lesson: nothing the page had is replaced unkept.
        const designOnly = start && hasDesign;
        dispatch({ type: 'notices/notify', kind: 'error', cause: 'course', text: t(designOnly ? 'course.damagedDesignShown' : 'course.damaged', { reason }) });
        if (!designOnly) return refuse();
        const { lesson: _lesson, step: _step, ...extras } = link.extras;
        open({ ...link, extras });
        refuse();
      });
      return true;
    },
  };
}
