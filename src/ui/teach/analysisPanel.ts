import { select } from 'd3-selection';
import type { View } from '../view';
import type { TeachContext } from './context';

/** The Function and B-basis panel. */
export function createAnalysisPanel(container: HTMLElement, _context: TeachContext): View {
  select(container).append('h2').attr('class', 'lesson-title').text('Function and B-basis');
  return { render() {} };
}
