import { select } from 'd3-selection';
import type { View } from '../view';
import type { TeachContext } from './context';

/** The Figures panel. */
export function createLessonsPanel(container: HTMLElement, _context: TeachContext): View {
  select(container).append('h2').attr('class', 'lesson-title').text('Figures');
  return { render() {} };
}
