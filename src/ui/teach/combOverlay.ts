import { select } from 'd3-selection';
import { combTeeth, extent } from '../../core/index';
import { polylinePath } from '../editor/paths';
import type { TeachContext } from './context';
import { diffAttr } from '../draw/selectionWrites';

/** The typical tooth is this share of the curve's size at scale ×1; a tooth is at most SPIKE typical teeth long. */
const TYPICAL_SHARE = 0.035;
const SPIKE = 2;

/** The median of the finite, non-zero |κ|: what a "typical" tooth measures, which one corner cannot move. */
export function typicalCurvature(kappa: Float64Array): number {
  const magnitudes = Array.from(kappa, Math.abs).filter((k) => Number.isFinite(k) && k > 0).sort((a, b) => a - b);
  return magnitudes.length === 0 ? 0 : magnitudes[Math.floor(magnitudes.length / 2)]!;
}

/**
 * The comb's scale and longest tooth for a curve of this size: the median tooth is TYPICAL_SHARE of the size,
 * times 2^power (the Comb scale control), and no tooth is longer than SPIKE of those.
 */
export function combLength(kappa: Float64Array, size: number, power: number): { readonly scale: number; readonly max: number } {
  const typical = typicalCurvature(kappa);
  const length = TYPICAL_SHARE * size * 2 ** power;
  return typical > 0 && size > 0 ? { scale: length / typical, max: SPIKE * length } : { scale: 0, max: 0 };
}

/** The curvature comb along the limit curve, in the editor's data layer 'comb'. */
export function createCombOverlay(context: TeachContext) {
  const layer = select(context.editor.dataLayer('comb')).attr('class', 'curvature-comb');
  const teeth = layer.append('path').attr('class', 'comb-teeth').attr('vector-effect', 'non-scaling-stroke');
  const envelope = layer.append('path').attr('class', 'comb-envelope').attr('vector-effect', 'non-scaling-stroke');

  return {
    /** Draws the comb of `curve` with curvature `kappa` at 2^power times the automatic length, or hides it (kappa null). */
    render(curve: Float64Array, kappa: Float64Array | null, closed: boolean, power: number): void {
      layer.call(diffAttr, 'display', () => (kappa === null ? 'none' : null));
      if (kappa === null) return;
      const { scale, max } = combLength(kappa, extent(curve), power);
      const tips = combTeeth(curve, kappa, { closed, scale, maxLength: max });
      let d = '';
      for (let i = 0; i < kappa.length; i++) {
        d += `M${curve[2 * i]!.toFixed(6)},${curve[2 * i + 1]!.toFixed(6)}L${tips[2 * i]!.toFixed(6)},${tips[2 * i + 1]!.toFixed(6)}`;
      }
      teeth.attr('d', d);
      envelope.attr('d', polylinePath(tips, closed));
    },
  };
}
