import { select } from 'd3-selection';
import type { AppState } from '../state/types';
import type { FrameResult } from '../worker/protocol';
import { equivalentSchemeText } from './format/equivalentScheme';
import { limitKind } from './format/limitKind';
import { maskInfoRows, type PropertyRow, type ShapeVerdicts } from './format/maskInfoRows';
import { schemeName, schemeParamsText } from './format/scheme';
import { curveVerdict, operatorVerdict } from './format/verdict';
import { curveShape } from './teach/curveShape';
import { createFormulaSection } from './properties/formulaSection';
import { createSymbolSection } from './properties/symbolSection';
import { setFlag, setText } from './draw/domWrites';
import { createInputsMemo } from './draw/inputsMemo';
import { diffAttr, diffText } from './draw/selectionWrites';
import type { View } from './view';
import { t } from '../i18n/catalog';

/**
 * The shape verdicts for the current design: S f with Function mode's finding for this scheme (if any), and the
 * curve with the check of the current polygon (when the limit is a continuous curve).
 */
export function shapeVerdicts(state: AppState, frame: FrameResult): ShapeVerdicts {
  const { finding } = state.teach.analysis;
  const mine = finding !== null && JSON.stringify(finding.scheme) === JSON.stringify(state.design.scheme) ? finding : null;
  const continuous = limitKind(frame.info) === 'continuous';
  const curve = continuous ? curveShape(state.design.points, frame.curve, state.design.closed) : null;
  return { operator: operatorVerdict(frame.info, mine), curve: curveVerdict(frame.info, curve) };
}

/**
 * What the papers say about the current mask: its formula with the current values, its symbol's factorisation
 * and roots, the rows from frame.info, its twin in the other family, and the readout. A second editor's
 * properties give their regions a suffix (" (right)"), so that every region's name is unique.
 */
export function createProperties(container: HTMLElement, options: { readonly nameSuffix?: string } = {}): View {
  const suffix = options.nameSuffix ?? '';
  const root = select(container);
  const schemeLine = root.append('p').attr('class', 'scheme-line');
  const formula = createFormulaSection(root, suffix);
  const symbol = createSymbolSection(root, suffix);
  const list = root.append('dl');
  const capped = root.append('p').attr('class', 'capped').property('hidden', true);
  const [schemeLineNode, cappedNode] = [schemeLine.node()!, capped.node()!];
  // The formula and symbol follow the scheme and the mask, which a drag leaves alone; the rows also hold the
  // verdicts, which follow the curve, and are rebuilt only when their text changes.
  const inputs = createInputsMemo();
  const rowsMemo = createInputsMemo();

  return {
    render(state, frame) {
      const { scheme } = state.design;
      // The planner lowers the level, not the worker: the note follows the plan of the frame asked for.
      const plan = state.frame.request?.plan;
      const capped = frame !== null && plan?.capped === true;
      if (inputs.changed([scheme, frame === null, frame?.dilation, capped, plan?.level], [frame?.mask])) {
        setText(schemeLineNode, `${schemeName(scheme)}: ${schemeParamsText(scheme)}`);
        formula.update(scheme);
        symbol.update(frame?.info ?? null, frame?.dilation ?? 2);
        setFlag(cappedNode, 'hidden', !capped);
        setText(cappedNode, capped ? t('properties.capped', { level: plan.level }) : '');
      }
      const rows: PropertyRow[] = frame ? maskInfoRows(frame.info, frame.dilation, scheme, shapeVerdicts(state, frame)) : [];
      const twin = equivalentSchemeText(scheme);
      if (twin !== null) rows.push({ key: 'twin', label: t('properties.sameMask'), value: twin });
      if (!rowsMemo.changed([rows.map((row) => `${row.key}|${row.value}`).join('\n')])) return;

      list
        .selectAll<HTMLDivElement, PropertyRow>('div.property')
        .data(rows, (d) => d.key)
        .join((enter) => {
          const row = enter.append('div').attr('class', 'property');
          row.append('dt');
          row.append('dd');
          return row;
        })
        .call(diffAttr, 'data-property', (d) => d.key)
        .call((row) => {
          row.select<HTMLElement>('dt').call(diffText, (d) => d.label);
          row.select<HTMLElement>('dd').call(diffText, (d) => d.value);
        })
        .order();
    },
  };
}
