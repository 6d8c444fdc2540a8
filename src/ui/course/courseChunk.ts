// The lessons' chunk: the player, the list, the editor, the built-in lessons, the checks, the link codec, and the
// reducer of a lesson shown or written, which ui/lazy/chunks.ts hands to the store's as the chunk arrives.
import { installLessonReducer } from '../../state/course/course';
import { reduceLessons } from '../../state/course/lessonReducer';

export const installLessons = (): void => installLessonReducer(reduceLessons);

export { createPlayer } from './player';
export { createLessonList } from './lessonList';
export { createLessonEditor } from './lessonEditor';
export { loadLesson, packForLink } from './lessonLinks';
