import { checkExpression } from '../../core/index';
import type { AppState } from '../../state/types';
import type { OperatorInput } from '../../worker/jobs/operator';
import { setAttr, setFlag, setText } from '../draw/domWrites';
import { createInputsMemo } from '../draw/inputsMemo';
import { schemeName, schemeParamsText } from '../format/scheme';
import type { View } from '../view';
import { createAnalysisJob } from './analysisJob';
import type { TeachContext } from './context';
import { createFunctionModeChart } from './functionModeChart';
import { t } from '../../i18n/catalog';
import { coreErrorText } from '../../i18n/coreErrors';

export interface PanelOperatorOptions {
  /** The accessible name of the chart for a state, e.g. "Operator S f (right)". */
  readonly name: (state: AppState) => string;
  /** The teaching worker's channel, one per panel. */
  readonly channel: string;
  /** Which panel it belongs to, as data-panel on its region. */
  readonly panel: 'left' | 'right';
}

/**
 * The S f chart of a panel whose subject is S f (its views hold 'sf': Pitolli Figs. 1 and 7), drawn in the panel
 * itself, first, right above its curve editor: every scheme of the panel's Function mode, f and the samples f(ξ_k).
 */
export function createPanelOperator(editorRegion: HTMLElement, context: TeachContext, options: PanelOperatorOptions): View {
  const region = editorRegion.ownerDocument.createElement('section');
  region.className = 'panel-subject panel-sf';
  region.dataset.panel = options.panel;
  region.hidden = true;
  const box = region.ownerDocument.createElement('div');
  box.className = 'chart panel-sf-chart';
  region.append(box);
  const chart = createFunctionModeChart(box);
  const svg = box.querySelector('svg');
  const message = region.ownerDocument.createElement('p');
  message.className = 'panel-sf-message';
  region.append(message);
  const job = createAnalysisJob(context, options.channel, 'operator', 'S f: ', () => draw(context.getState()));

  const schemesOf = (state: AppState) => state.teach.analysis.compare?.schemes ?? [state.design.scheme];

  function draw(state: AppState): void {
    const { analysis } = state.teach;
    const check = checkExpression(analysis.expression);
    if (!check.ok || job.error !== '' || job.output === null) {
      chart.clear(!check.ok ? t('teach.panelOperator.fixFXTo') : job.error !== '' ? t('teach.panelOperator.sFCannotBe') : t('teach.sf.computing'));
      setText(message, check.ok ? job.error : `f(x): ${coreErrorText(check.error)}`);
      return;
    }
    const labels = schemesOf(state).map((s) => `${schemeName(s)} ${schemeParamsText(s)}`);
    const unreachable = chart.draw(job.output, analysis.compare?.styles ?? ['solid'], labels);
    setText(message, unreachable === null ? '' : `S f: ${unreachable}.`);
  }

  const inputs = createInputsMemo();

  return {
    render(state) {
      const { analysis, lessons } = state.teach;
      const shown = lessons.views.includes('sf') && analysis.functionMode;
      // Right above the editor, outside it: the editor keeps its own height for the curve.
      if (region.nextElementSibling !== editorRegion) editorRegion.before(region);
      setFlag(region, 'hidden', !shown);
      const name = options.name(state);
      setAttr(region, 'aria-label', name);
      if (svg !== null) setAttr(svg, 'aria-label', name);
      setAttr(editorRegion, 'data-views', lessons.views.join(' '));
      if (!shown || !inputs.changed([analysis, state.design.scheme])) return;
      const input: OperatorInput = { schemes: schemesOf(state), expression: analysis.expression, interval: analysis.interval };
      if (checkExpression(analysis.expression).ok) job.send(input);
      draw(state);
    },
  };
}
