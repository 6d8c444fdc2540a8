import { t } from '../../i18n/catalog';
import type { AppState } from '../../state/types';
import type { Layout } from '../layout';
import { courseChunk } from '../lazy/chunks';
import { lazyView } from '../lazy/lazyView';
import { withChunk } from '../lazy/withChunk';
import type { Dispatch, View } from '../view';

type Course = Awaited<ReturnType<typeof courseChunk.load>>;

/**
 * Where the lessons stand on the page: the player bar at the top of the stage, over the drawing (in an embed and on a
 * phone too), and the lesson editor as the first card of the teaching region. Their code is the lessons' chunk,
 * asked for as soon as a lesson is shown; the Lessons button opens the list.
 */
export function createCourseViews(layout: Layout, options: { readonly dispatch: Dispatch; readonly getState: () => AppState }): { readonly views: View[]; readonly openList: () => void } {
  const { dispatch, getState } = options;
  const doc = layout.app.ownerDocument;
  const playerBox = doc.createElement('section');
  playerBox.className = 'course-player';
  playerBox.hidden = true;
  layout.stage.prepend(playerBox);
  const teaching = layout.lessons.gallery.parentElement!;
  const editorBox = doc.createElement('section');
  editorBox.className = 'course-editor lesson';
  editorBox.hidden = true;
  teaching.prepend(editorBox);
  const shown = (state: AppState): boolean => state.course.lesson !== null || state.course.request !== null;
  const notify = (text: string): void => dispatch({ type: 'notices/notify', kind: 'error', text });
  const focusEditor = (): void => {
    requestAnimationFrame(() => {
      editorBox.scrollIntoView({ block: 'nearest' });
      editorBox.querySelector<HTMLInputElement>('input')?.focus();
    });
  };
  let list: ReturnType<Course['createLessonList']> | null = null;
  return {
    views: [
      lazyView({ chunk: courseChunk, what: t('course.player'), container: playerBox, needed: shown, build: (m) => m.createPlayer(playerBox, { dispatch, getState, onEdit: focusEditor }) }),
      lazyView({ chunk: courseChunk, what: t('course.editor'), container: editorBox, needed: (state) => state.course.editing, build: (m) => m.createLessonEditor(editorBox, { dispatch, getState }) }),
    ],
    openList: () => withChunk(courseChunk, t('course.list.title'), notify, (m) => {
      list ??= m.createLessonList(doc.body, (action, event) => {
        dispatch(action, event);
        if (action.type === 'course/new') focusEditor();
      });
      list.open();
    }),
  };
}
