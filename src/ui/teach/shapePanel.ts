import { select } from 'd3-selection';
import type { View } from '../view';
import type { TeachContext } from './context';

/** The Shape checks panel. */
export function createShapePanel(container: HTMLElement, _context: TeachContext): View {
  select(container).append('h2').attr('class', 'lesson-title').text('Shape checks');
  return { render() {} };
}
