import { select } from 'd3-selection';
import { curvature } from '../../core/index';
import type { AppState } from '../../state/types';
import type { FrameResult } from '../../worker/protocol';
import { labelledCheckbox } from '../dom';
import { setFlag, setText } from '../draw/domWrites';
import type { View } from '../view';
import { createCombOverlay } from './combOverlay';
import { createCurvaturePlot } from './combPlot';
import type { TeachContext } from './context';

const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';
const smoothnessName = (r: number): string => `C${String(r).replace(/\d/g, (d) => SUPERSCRIPT[Number(d)]!)}`;

/** What the comb shows for a curve of smoothness C^r (r from the mask's symbol). */
export function smoothnessNote(smoothness: number): string {
  if (smoothness <= 0) {
    return 'This curve is only C⁰: its tangent jumps at the corners, so there the teeth swing round and the curvature spikes, growing with the level instead of settling.';
  }
  if (smoothness === 1) {
    return 'This curve is C¹: the tangent turns continuously, but the curvature need not exist everywhere; spikes show where it grows as the level rises. A C² scheme gives a continuous comb.';
  }
  return `This curve is ${smoothnessName(smoothness)}: the curvature varies continuously, and the comb settles as the level rises.`;
}

/** The Curvature comb checkbox, the comb on the editor and the κ(t) plot, from the exact limit points. */
export function createCombSection(container: HTMLElement, context: TeachContext): View {
  const section = select(container).append('section').attr('class', 'shape-section shape-comb');
  section.append('h3').text('Curvature');
  const checkbox = labelledCheckbox(section.node()!, 'Curvature comb');
  checkbox.addEventListener('change', (event) => context.dispatch({ type: 'shape/setComb', on: checkbox.checked }, event));
  const note = section.append('p').attr('class', 'shape-hint');
  const noteNode = note.node()!;
  const overlay = createCombOverlay(context);
  const plot = createCurvaturePlot(section.node()!);
  let drawn: { frame: FrameResult | null; closed: boolean; on: boolean } | null = null;

  return {
    render(state: AppState, frame: FrameResult | null) {
      const { comb } = state.teach.shape;
      const { closed } = state.design;
      setFlag(checkbox, 'checked', comb);
      setText(noteNode, comb && frame !== null ? smoothnessNote(frame.info.smoothness) : 'Teeth along the normal, as long as the curvature: where the curve bends, and which way.');
      if (drawn !== null && drawn.frame === frame && drawn.closed === closed && drawn.on === comb) return;
      drawn = { frame, closed, on: comb };
      const curve = frame?.curve ?? new Float64Array(0);
      const kappa = comb && curve.length >= 6 ? curvature(curve, closed) : null;
      overlay.render(curve, kappa, closed);
      plot.render(kappa, frame === null ? 1 : frame.dilation ** -frame.level);
    },
  };
}
