import type { View } from '../view';
import { block } from '../dom';
import { createCascadeView } from './cascadeView';
import { createCompare } from './compare';
import type { TeachContext } from './context';
import { createGallery } from './gallery';
import { createIterations } from './iterations';

/** The Figures panel: the gallery of the papers' figures, the iterations, pins and sweeps, and the cascade view. */
export function createLessonsPanel(container: HTMLElement, context: TeachContext): View {
  const views = [
    createGallery(block(container, 'lesson-part gallery'), context),
    createIterations(block(container, 'lesson-part iterations'), context),
    createCompare(block(container, 'lesson-part compare'), context),
    createCascadeView(block(container, 'lesson-part cascade'), context),
  ];
  return {
    render(state, frame) {
      for (const view of views) view.render(state, frame);
    },
  };
}
