import { makeMask } from '../../schemes/index';
import { checkExpression, maskInfo, type MaskInfo } from '../../core/index';
import { intervalError, isPreset, PRESETS, type AnalysisState } from '../../state/teach/analysis';
import type { AppState, Scheme } from '../../state/types';
import type { OperatorInput, OperatorOutput } from '../../worker/jobs/operator';
import { appendElement, labelledSelect, setValue } from '../dom';
import { schemeName, schemeParamsText } from '../format/scheme';
import { countText, operatorVerdict } from '../format/verdict';
import type { View } from '../view';
import type { TeachContext } from './context';
import { createFunctionModeChart } from './functionModeChart';
import { createAnalysisJob } from './analysisJob';
import { labelledInput, messageLine, toggledSection } from './functionModeFields';
import { setFlag } from '../draw/domWrites';
import { t } from '../../i18n/catalog';
import { coreErrorText } from '../../i18n/coreErrors';
import { MAX_EXPRESSION_LENGTH } from '../../core/budgets';

// The entry for an f(x) of one's own, which no preset names.
const CUSTOM = 'own';

/** Function mode: f(x) typed or chosen, its samples f(ξ_k), S f (22) drawn, and the sign changes that show shape kept or lost. */
export function createFunctionModeView(container: HTMLElement, context: TeachContext): View {
  const doc = container.ownerDocument;
  const { toggle, body } = toggledSection(container, 'analysis-function', t('teach.functionModeView.functionMode'), t('teach.functionModeView.functionModeSF'));

  const preset = labelledSelect(body, t('teach.functionModeView.testFunction'), [
    { value: CUSTOM, label: t('teach.functionModeView.yourOwnFX') },
    ...Object.entries(PRESETS).map(([value, spec]) => ({ value, label: spec.label() })),
  ]);
  const expression = labelledInput(body, 'f(x)', 'text');
  expression.maxLength = MAX_EXPRESSION_LENGTH;
  expression.spellcheck = false;
  expression.autocomplete = 'off';
  const interval = appendElement('div', body, 'analysis-interval');
  const a = labelledInput(interval, 'a', 'number');
  const b = labelledInput(interval, 'b', 'number');
  const message = messageLine(body, 'function-message');
  expression.setAttribute('aria-describedby', message.id);

  const chartBox = appendElement('div', body, 'chart analysis-chart');
  const chart = createFunctionModeChart(chartBox);
  const counts = appendElement('table', body, 'data-table analysis-counts');
  counts.setAttribute('aria-label', t('teach.functionModeView.signChanges'));
  const verdict = appendElement('ul', body, 'analysis-verdict');
  verdict.setAttribute('aria-label', t('teach.functionModeView.shapeVerdict'));

  const job = createAnalysisJob(context, 'analysis/operator', 'operator', 'S f: ', () => {
    report(context.getState());
    show(context.getState());
  });
  let fieldError = '';

  toggle.addEventListener('change', (event) => context.dispatch({ type: 'analysis/setFunctionMode', on: toggle.checked }, event));
  preset.addEventListener('change', (event) => {
    if (isPreset(preset.value)) context.dispatch({ type: 'analysis/setPreset', preset: preset.value }, event);
  });
  expression.addEventListener('input', (event) => context.dispatch({ type: 'analysis/setExpression', expression: expression.value }, event));
  const commitInterval = (event: Event) => {
    const error = intervalError(a.valueAsNumber, b.valueAsNumber);
    fieldError = error ?? '';
    if (error === null) context.dispatch({ type: 'analysis/setInterval', interval: [a.valueAsNumber, b.valueAsNumber] }, event);
    else show(context.getState());
  };
  a.addEventListener('change', commitInterval);
  b.addEventListener('change', commitInterval);

  function schemesOf(analysis: AnalysisState, design: Scheme): readonly Scheme[] {
    return analysis.compare?.schemes ?? [design];
  }

  function labelsOf(state: AppState): string[] {
    return schemesOf(state.teach.analysis, state.design.scheme).map((s) => `${schemeName(s)} ${schemeParamsText(s)}`);
  }

  function show(state: AppState): void {
    const { output, error: jobError } = job;
    const analysis = state.teach.analysis;
    const check = checkExpression(analysis.expression);
    expression.setAttribute('aria-invalid', String(!check.ok));
    const problem = check.ok ? fieldError || jobError : `f(x): ${coreErrorText(check.error)}`;
    message.textContent = problem;
    message.classList.toggle('error', problem !== '');
    if (!check.ok || jobError || output === null) {
      chart.clear(check.ok ? (jobError ? t('teach.functionModeView.sFCannotBe') : t('teach.sf.computing')) : t('teach.functionModeView.fixFXTo'));
      counts.replaceChildren();
      return;
    }
    const styles = analysis.compare?.styles ?? ['solid'];
    const labels = labelsOf(state);
    const unreachable = chart.draw(output, styles, labels);
    if (unreachable !== null) {
      message.textContent = `S f: ${unreachable}.`;
      message.classList.add('error');
    }
    drawCounts(output, labels);
    drawVerdicts(output, labels, state);
  }

  /** The test function as the verdict names it: the preset's name, else the typed expression. */
  function fName(analysis: AnalysisState): string {
    return analysis.preset === null ? `f(x) = ${analysis.expression}` : `f = ${PRESETS[analysis.preset].label()}`;
  }

  function drawVerdicts(result: OperatorOutput, labels: readonly string[], state: AppState): void {
    const f = fName(state.teach.analysis);
    const items = result.curves.map((curve, k) => {
      const li = doc.createElement('li');
      const found = operatorVerdict(infoOf(curve.scheme), { f, monotone: curve.shape.monotone, convex: curve.shape.convex });
      li.dataset.outcome = found.outcome;
      const name = doc.createElement('strong');
      name.textContent = `${labels[k] ?? ''}: `;
      li.append(name, `shape ${found.text}.`);
      return li;
    });
    verdict.replaceChildren(...items);
  }

  function drawCounts(result: OperatorOutput, labels: readonly string[]): void {
    const row = (cells: readonly string[], header = false) => {
      const tr = doc.createElement('tr');
      cells.forEach((text, i) => {
        const cell = doc.createElement(header || i === 0 ? 'th' : 'td');
        if (!header && i === 0) cell.setAttribute('scope', 'row');
        cell.textContent = text;
        tr.append(cell);
      });
      return tr;
    };
    // Sign changes with rounding-sized differences as zeros, samples → S f; a count that grows with the grid is
    // not a number of S f and is not shown as one.
    const rows = [row(['samples → S f', 'Δ changes (monotone)', 'Δ² changes (convex)'], true)];
    result.curves.forEach((curve, k) => {
      const { monotone, convex } = curve.shape;
      rows.push(row([labels[k] ?? '', `${monotone.samples} → ${countText(monotone)}`, `${convex.samples} → ${countText(convex)}`]));
    });
    counts.replaceChildren(...rows);
  }

  const infos = new Map<string, MaskInfo>();
  function infoOf(scheme: Scheme): MaskInfo {
    const key = JSON.stringify(scheme);
    let info = infos.get(key);
    if (info === undefined) {
      info = maskInfo(makeMask(scheme));
      if (infos.size > 32) infos.clear();
      infos.set(key, info);
    }
    return info;
  }

  /** The live scheme's finding goes to the store, for the Properties panel's verdict. */
  function report(state: AppState): void {
    const key = JSON.stringify(state.design.scheme);
    const live = job.output?.curves.find((curve) => JSON.stringify(curve.scheme) === key);
    const finding = live === undefined ? null : { scheme: live.scheme, f: fName(state.teach.analysis), monotone: live.shape.monotone, convex: live.shape.convex };
    context.dispatch({ type: 'analysis/found', finding });
  }

  return {
    render(state) {
      const analysis = state.teach.analysis;
      toggle.checked = analysis.functionMode;
      setFlag(body, 'hidden', !analysis.functionMode);
      setValue(preset, analysis.preset ?? CUSTOM);
      if (doc.activeElement !== expression) setValue(expression, analysis.expression);
      if (doc.activeElement !== a) setValue(a, String(analysis.interval[0]));
      if (doc.activeElement !== b) setValue(b, String(analysis.interval[1]));
      if (!analysis.functionMode) return;

      const schemes = schemesOf(analysis, state.design.scheme);
      const input: OperatorInput = { schemes, expression: analysis.expression, interval: analysis.interval };
      if (checkExpression(analysis.expression).ok) job.send(input);
      show(state);
    },
  };
}
