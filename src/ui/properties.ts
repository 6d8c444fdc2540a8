import { select } from 'd3-selection';
import type { FrameResult } from '../worker/protocol';
import { equivalentSchemeText } from './format/equivalentScheme';
import { maskInfoRows, type PropertyRow } from './format/maskInfoRows';
import { formatMs } from './format/number';
import { schemeName, schemeParamsText } from './format/scheme';
import { createFormulaSection } from './properties/formulaSection';
import { createSymbolSection } from './properties/symbolSection';
import { setFlag, setText } from './draw/domWrites';
import { createInputsMemo } from './draw/inputsMemo';
import { diffAttr, diffText } from './draw/selectionWrites';
import type { View } from './view';

export interface PropertiesView extends View {
  /** The time the last render of all views took; shown in the speed readout. */
  setDrawMs(ms: number): void;
}

/** The speed readout: worker compute time, draw time and the number of limit-curve points. */
export function readoutText(frame: FrameResult, drawMs: number | null): string {
  const points = Math.floor(frame.curve.length / 2);
  const draw = drawMs === null ? '—' : formatMs(drawMs);
  return `compute ${formatMs(frame.computeMs)} · draw ${draw} · ${points.toLocaleString('en')} curve points`;
}

/**
 * What the papers say about the current mask: its formula with the current values, its symbol's factorisation
 * and roots, the rows from frame.info, its twin in the other family, and the readout.
 */
export function createProperties(container: HTMLElement): PropertiesView {
  const root = select(container);
  root.append('h2').attr('class', 'properties-title').text('Properties');
  const schemeLine = root.append('p').attr('class', 'scheme-line');
  const formula = createFormulaSection(root);
  const symbol = createSymbolSection(root);
  const list = root.append('dl');
  const capped = root.append('p').attr('class', 'capped').property('hidden', true);
  const readout = root.append('p').attr('class', 'readout').property('hidden', true);
  const [schemeLineNode, cappedNode, readoutNode] = [schemeLine.node()!, capped.node()!, readout.node()!];
  let drawMs: number | null = null;
  let shownFrame: FrameResult | null = null;
  // The panel reads the scheme and the mask's properties, which a drag leaves alone (frame.info follows from
  // the mask and the dilation); only the readout changes with every frame.
  const inputs = createInputsMemo();
  const showReadout = (): void => {
    setFlag(readoutNode, 'hidden', shownFrame === null);
    setText(readoutNode, shownFrame ? readoutText(shownFrame, drawMs) : '');
  };

  return {
    render(state, frame) {
      shownFrame = state.showReadout ? frame : null;
      showReadout();
      const { scheme } = state.design;
      if (!inputs.changed([scheme, frame === null, frame?.dilation, frame?.capped, frame?.level], [frame?.mask])) return;
      setText(schemeLineNode, `${schemeName(scheme)}: ${schemeParamsText(scheme)}`);
      formula.update(scheme);
      symbol.update(frame?.info ?? null, frame?.dilation ?? 2);
      const rows: PropertyRow[] = frame ? maskInfoRows(frame.info, frame.dilation, scheme) : [];
      const twin = equivalentSchemeText(scheme);
      if (twin !== null) rows.push({ key: 'twin', label: 'Same mask as', value: twin });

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

      setFlag(cappedNode, 'hidden', !frame?.capped);
      setText(cappedNode, frame?.capped ? `Level lowered to ${frame.level} to keep the work bounded.` : '');
    },
    setDrawMs(ms) {
      drawMs = ms;
      if (shownFrame !== null) setText(readoutNode, readoutText(shownFrame, drawMs));
    },
  };
}
