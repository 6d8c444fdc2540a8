import type { View } from '../view';
import { createCombSection } from './combSection';
import type { TeachContext } from './context';
import { createConvexityBadges } from './convexityBadges';
import { createLineTool } from './lineTool';
import { createLineToolReadout } from './lineToolReadout';

/** The Shape checks panel: crossings with a line, convexity badges and the curvature comb (Pitolli §1). */
export function createShapePanel(container: HTMLElement, context: TeachContext): View {
  const lineTool = createLineTool(context);
  const views: View[] = [
    createLineToolReadout(container, context),
    createConvexityBadges(container, context),
    createCombSection(container, context),
  ];
  return {
    render(state, frame) {
      lineTool.render(state);
      for (const view of views) view.render(state, frame);
    },
  };
}
