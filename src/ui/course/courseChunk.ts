// The lessons' chunk: the player, the list, the editor, the built-in lessons, the checks and the link codec.
export { createPlayer } from './player';
export { createLessonList } from './lessonList';
export { createLessonEditor } from './lessonEditor';
export { loadLesson, packForLink } from './lessonLinks';
