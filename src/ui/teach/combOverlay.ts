import { select } from 'd3-selection';
import { combScale, combTeeth, extent } from '../../core/index';
import { polylinePath } from '../editor/paths';
import type { TeachContext } from './context';

/** At most this many teeth are drawn (plus every spike): more would fill the comb solid. */
const MAX_TEETH = 240;
/** A tooth may be this many times as long as the typical tooth; longer ones are spikes, drawn capped. */
const SPIKE = 3;

/** The curvature comb along the limit curve, in the editor's data layer 'comb'. */
export function createCombOverlay(context: TeachContext) {
  const layer = select(context.editor.dataLayer('comb')).attr('class', 'curvature-comb');
  const teeth = layer.append('path').attr('class', 'comb-teeth').attr('vector-effect', 'non-scaling-stroke');
  const envelope = layer.append('path').attr('class', 'comb-envelope').attr('vector-effect', 'non-scaling-stroke');

  return {
    /** Draws the comb of `curve` with curvature `kappa`, or hides it when `kappa` is null. */
    render(curve: Float64Array, kappa: Float64Array | null, closed: boolean): void {
      layer.attr('display', kappa === null ? 'none' : null);
      if (kappa === null) return;
      const n = kappa.length;
      const size = extent(curve);
      const scale = combScale(kappa, size);
      const typical = scale > 0 ? (0.1 * size) / scale : Infinity;
      const tips = combTeeth(curve, kappa, closed, scale, SPIKE * 0.1 * size);
      const stride = Math.max(1, Math.ceil(n / MAX_TEETH));
      let d = '';
      for (let i = 0; i < n; i++) {
        if (i % stride !== 0 && !(Math.abs(kappa[i]!) > SPIKE * typical)) continue;
        d += `M${curve[2 * i]!.toFixed(6)},${curve[2 * i + 1]!.toFixed(6)}L${tips[2 * i]!.toFixed(6)},${tips[2 * i + 1]!.toFixed(6)}`;
      }
      teeth.attr('d', d);
      envelope.attr('d', polylinePath(tips, closed));
    },
  };
}
