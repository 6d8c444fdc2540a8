import type { Selection } from 'd3-selection';
import type { Scheme } from '../../state/types';
import { setText } from '../draw/domWrites';
import { maskFormula } from './formula';
import { createMathLines } from './mathml';
import { t } from '../../i18n/catalog';

export interface FormulaSection {
  /** Shows the family's mask formula, first with symbols and then with the scheme's values. */
  update(scheme: Scheme): void;
}

/** The mask formula as mathematics (MathML Core, rendered natively; no script library, no inline style). */
export function createFormulaSection(parent: Selection<HTMLElement, unknown, null, undefined>, suffix = ''): FormulaSection {
  const section = parent.append('section').attr('class', 'properties-formula').attr('aria-label', t('properties.formula', { suffix }));
  const heading = section.append('h3').attr('class', 'properties-subtitle');
  heading.append('span').text(t('properties.formulaHeading'));
  const name = heading.append('span').attr('class', 'formula-name');
  const nameNode = name.node()!;
  // A long formula scrolls sideways in a narrow column (two editors side by side, a phone); a keyboard stop lets
  // it be scrolled without a mouse.
  const box = (className: string, name: string) =>
    section.append('div').attr('class', `formula formula-continued ${className}`).attr('role', 'group').attr('aria-label', name).attr('tabindex', 0);
  const general = createMathLines(box('formula-general', t('properties.formulaSymbols', { suffix })).node()!);
  const instance = createMathLines(box('formula-instance', t('properties.formulaValues', { suffix })).attr('data-formula', 'instance').node()!);

  return {
    update(scheme) {
      const formula = maskFormula(scheme);
      setText(nameNode, formula.name);
      general.show(formula.general);
      instance.show(formula.instance);
    },
  };
}
