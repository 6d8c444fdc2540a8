import { createInputsMemo } from '../draw/inputsMemo';
import type { View } from '../view';
import { createBBasisView } from './bbasisView';
import type { TeachContext } from './context';
import { createFunctionModeView } from './functionModeView';

/** The Function and B-basis panel: the operator S f (Pitolli §5) and the blending B-basis on [α, β] (Gori–Pezza–Pitolli §3). */
export function createAnalysisPanel(container: HTMLElement, context: TeachContext): View {
  const views = [createFunctionModeView(container, context), createBBasisView(container, context)];
  // The panel reads its own slice, the scheme and the mask's properties: a drag changes none of them.
  const inputs = createInputsMemo();
  return {
    render(state, frame) {
      const focused = container.ownerDocument.activeElement;
      if (!inputs.changed([state.teach.analysis, state.design.scheme, frame === null, frame?.dilation, focused], [frame?.mask])) return;
      for (const view of views) view.render(state, frame);
    },
  };
}
