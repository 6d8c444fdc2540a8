import type { Selection } from 'd3-selection';
import type { MaskInfo } from '../../core/index';
import { setFlag, setText } from '../draw/domWrites';
import { factorisation, remainderPolynomial } from './factorisation';
import { createMathLines } from './mathml';
import { createRootsPlot } from './rootsPlot';
import { rootsCaption } from './rootsText';
import { t } from '../../i18n/catalog';

export interface SymbolSection {
  /** Shows the factorisation p = box^r · q of the frame's mask, q's coefficients and q's roots; null hides it. */
  update(info: MaskInfo | null, dilation: number): void;
}

/** The symbol p(z) = Σ a_k z^k factorised, and the roots of its remaining factor q in the complex plane. */
export function createSymbolSection(parent: Selection<HTMLElement, unknown, null, undefined>, suffix = ''): SymbolSection {
  const section = parent.append('section').attr('class', 'properties-symbol').attr('aria-label', t('properties.symbolName', { suffix }));
  section.append('h3').attr('class', 'properties-subtitle').text(t('properties.symbol'));
  const lines = createMathLines(section
      .append('div')
      .attr('class', 'formula')
      .attr('data-formula', 'factorisation')
      // Scrolls sideways when long (see formulaSection.ts): a keyboard stop.
      .attr('role', 'group')
      .attr('aria-label', t('properties.factorised', { suffix }))
      .attr('tabindex', 0)
      .node()!);
  const plot = createRootsPlot(section);
  const caption = section.append('p').attr('class', 'roots-caption');
  const [sectionNode, captionNode] = [section.node()!, caption.node()!];

  return {
    update(info, dilation) {
      setFlag(sectionNode, 'hidden', info === null);
      if (info === null) return;
      lines.show([factorisation(info.factors, dilation), remainderPolynomial(info.remainder)]);
      plot.update(info.roots);
      setText(captionNode, rootsCaption(info.roots, info.remainder.length));
    },
  };
}
