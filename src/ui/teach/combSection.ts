import { select } from 'd3-selection';
import { curvature } from '../../core/index';
import { COMB_SCALE_RANGE } from '../../state/teach/shape';
import type { AppState } from '../../state/types';
import type { FrameResult } from '../../worker/protocol';
import { labelledCheckbox, setValue, uniqueId } from '../dom';
import { setFlag, setText } from '../draw/domWrites';
import { limitKind } from '../format/limitKind';
import type { View } from '../view';
import { createCombOverlay } from './combOverlay';
import { createCurvaturePlot } from './combPlot';
import type { TeachContext } from './context';
import { t } from '../../i18n/catalog';
import { MAX_TEETH } from '../../core/budgets';
import { localDigits } from '../format/localNumber';

const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';
const smoothnessName = (r: number): string => `C${String(r).replace(/\d/g, (d) => SUPERSCRIPT[Number(d)]!)}`;

/** What the comb shows for a curve of smoothness C^r (r from the mask's symbol). */
export function smoothnessNote(smoothness: number): string {
  if (smoothness <= 0) {
    return t('teach.combSection.thisCurveIsOnly');
  }
  if (smoothness === 1) {
    return t('teach.combSection.thisCurveIsC');
  }
  return t('teach.comb.smooth', { smoothness: smoothnessName(smoothness) });
}

/** Every `stride`-th point of a sampled curve (and, open, its last), so that the comb has at most MAX_TEETH teeth. */
export function evenSamples(curve: Float64Array, closed: boolean, max = MAX_TEETH): { readonly points: Float64Array; readonly stride: number } {
  const n = curve.length / 2;
  const stride = Math.max(1, Math.ceil(n / max));
  if (stride === 1) return { points: curve, stride };
  const kept: number[] = [];
  for (let i = 0; i < n; i += stride) kept.push(curve[2 * i]!, curve[2 * i + 1]!);
  if (!closed && (n - 1) % stride !== 0) kept.push(curve[2 * n - 2]!, curve[2 * n - 1]!);
  return { points: Float64Array.from(kept), stride };
}

/** The comb scale's label: 2^power as a factor, "×1", "×2", "×½". */
export function combScaleText(power: number): string {
  const factor = 2 ** power;
  return localDigits(factor >= 1 ? `×${Number(factor.toPrecision(3))}` : `×1/${Number((1 / factor).toPrecision(3))}`);
}

/**
 * The Curvature comb checkbox and its Comb scale, the comb on the editor and the κ(t) plot. The curvature is taken
 * at evenly spaced exact limit points, at most MAX_TEETH of them, and the comb is sized by its median tooth.
 */
export function createCombSection(container: HTMLElement, context: TeachContext): View {
  const section = select(container).append('section').attr('class', 'shape-section shape-comb');
  section.append('h3').text(t('teach.combSection.curvature'));
  const checkbox = labelledCheckbox(section.node()!, t('teach.combSection.curvatureComb'));
  checkbox.addEventListener('change', (event) => context.dispatch({ type: 'shape/setComb', on: checkbox.checked }, event));
  const scaleField = section.append('div').attr('class', 'field comb-scale');
  const scale = scaleField.append('input').attr('type', 'range').attr('id', uniqueId('comb-scale'))
    .attr('min', -COMB_SCALE_RANGE).attr('max', COMB_SCALE_RANGE).attr('step', 0.25).node()!;
  scaleField.insert('label', 'input').attr('for', scale.id).text(t('teach.combSection.combScale'));
  const scaleOutput = scaleField.append('output').attr('for', scale.id).node()!;
  scale.addEventListener('input', (event) => context.dispatch({ type: 'shape/setCombScale', scale: scale.valueAsNumber }, event));
  const note = section.append('p').attr('class', 'shape-hint');
  const noteNode = note.node()!;
  const overlay = createCombOverlay(context);
  const plot = createCurvaturePlot(section.node()!);
  let drawn: { frame: FrameResult | null; closed: boolean; on: boolean; power: number } | null = null;

  return {
    render(state: AppState, frame: FrameResult | null) {
      const { comb, combScale } = state.teach.shape;
      const { closed } = state.design;
      setFlag(checkbox, 'checked', comb);
      setFlag(scaleField.node()!, 'hidden', !comb);
      setValue(scale, String(combScale));
      setText(scaleOutput, combScaleText(combScale));
      const continuous = frame !== null && limitKind(frame.info) === 'continuous';
      setText(noteNode, !comb || frame === null
        ? t('teach.combSection.teethAlongTheNormal')
        : continuous ? smoothnessNote(frame.info.smoothness) : t('teach.combSection.theLimitIsNot'));
      if (drawn !== null && drawn.frame === frame && drawn.closed === closed && drawn.on === comb && drawn.power === combScale) return;
      drawn = { frame, closed, on: comb, power: combScale };
      const curve = frame?.curve ?? new Float64Array(0);
      const { points, stride } = evenSamples(curve, closed);
      const kappa = comb && continuous && points.length >= 6 ? curvature(points, closed) : null;
      overlay.render(points, kappa, closed, combScale);
      plot.render(kappa, frame === null ? 1 : stride * frame.dilation ** -frame.level);
    },
  };
}
