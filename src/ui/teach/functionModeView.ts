import { checkExpression, MAX_EXPRESSION_LENGTH } from '../../core/index';
import { intervalError, isPreset, PRESETS, type AnalysisState } from '../../state/teach/analysis';
import type { AppState, Scheme } from '../../state/types';
import type { OperatorInput, OperatorOutput } from '../../worker/jobs/operator';
import { labelledSelect, setValue, uniqueId } from '../dom';
import { shapeText } from '../format/maskInfoRows';
import { schemeName, schemeParamsText } from '../format/scheme';
import type { View } from '../view';
import type { TeachContext } from './context';
import { createFunctionModeChart } from './functionModeChart';
import { labelledInput, toggledSection } from './functionModeFields';

const CUSTOM = 'custom';

/** Function mode: f(x) typed or chosen, its samples f(ξ_k), S f (22) drawn, and the sign changes that show shape kept or lost. */
export function createFunctionModeView(container: HTMLElement, context: TeachContext): View {
  const doc = container.ownerDocument;
  const { toggle, body } = toggledSection(container, 'analysis-function', 'Function mode', 'Function mode (S f)');

  const preset = labelledSelect(body, 'Test function', [
    { value: CUSTOM, label: 'your own f(x)' },
    ...Object.entries(PRESETS).map(([value, spec]) => ({ value, label: spec.label })),
  ]);
  const expression = labelledInput(body, 'f(x)', 'text');
  expression.maxLength = MAX_EXPRESSION_LENGTH;
  expression.spellcheck = false;
  expression.autocomplete = 'off';
  const interval = doc.createElement('div');
  interval.className = 'analysis-interval';
  body.append(interval);
  const a = labelledInput(interval, 'a', 'number');
  const b = labelledInput(interval, 'b', 'number');
  const message = doc.createElement('p');
  message.className = 'analysis-message';
  message.id = uniqueId('function-message');
  message.setAttribute('aria-live', 'polite');
  body.append(message);
  expression.setAttribute('aria-describedby', message.id);

  const chartBox = doc.createElement('div');
  chartBox.className = 'chart analysis-chart';
  body.append(chartBox);
  const chart = createFunctionModeChart(chartBox);
  const counts = doc.createElement('table');
  counts.className = 'analysis-counts';
  counts.setAttribute('aria-label', 'Sign changes');
  body.append(counts);
  const verdict = doc.createElement('p');
  verdict.className = 'analysis-verdict';
  body.append(verdict);

  let sentKey = '';
  let output: OperatorOutput | null = null;
  let jobError = '';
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
    const analysis = state.teach.analysis;
    const check = checkExpression(analysis.expression);
    expression.setAttribute('aria-invalid', String(!check.ok));
    const problem = check.ok ? fieldError || jobError : `f(x): ${check.error}`;
    message.textContent = problem;
    message.classList.toggle('error', problem !== '');
    if (!check.ok || jobError || output === null) {
      chart.clear(check.ok ? (jobError ? 'S f cannot be drawn' : 'computing S f …') : 'fix f(x) to draw S f');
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
    const first = result.curves[0];
    const rows = [row(['', 'Δ changes (monotone)', 'Δ² changes (convex)'], true)];
    if (first) rows.push(row(['samples f(ξ_k)', String(first.sampleChanges.first), String(first.sampleChanges.second)]));
    result.curves.forEach((curve, k) => {
      rows.push(row([`S f, ${labels[k] ?? ''}`, String(curve.operatorChanges.first), String(curve.operatorChanges.second)]));
    });
    counts.replaceChildren(...rows);
  }

  return {
    render(state, frame) {
      const analysis = state.teach.analysis;
      toggle.checked = analysis.functionMode;
      body.hidden = !analysis.functionMode;
      setValue(preset, analysis.preset ?? CUSTOM);
      if (doc.activeElement !== expression) setValue(expression, analysis.expression);
      if (doc.activeElement !== a) setValue(a, String(analysis.interval[0]));
      if (doc.activeElement !== b) setValue(b, String(analysis.interval[1]));
      verdict.textContent = frame
        ? `Does the current mask preserve shape? ${shapeText(frame.info, frame.dilation)}.`
        : '';
      if (!analysis.functionMode) return;

      const schemes = schemesOf(analysis, state.design.scheme);
      const input: OperatorInput = { schemes, expression: analysis.expression, interval: analysis.interval };
      const key = JSON.stringify(input);
      if (key !== sentKey && checkExpression(analysis.expression).ok) {
        sentKey = key;
        context.jobs.run('analysis/operator', 'operator', input, (result) => {
          output = result.ok ? result.output : null;
          jobError = result.ok ? '' : `S f: ${result.error}`;
          show(context.getState());
        });
      }
      show(state);
    },
  };
}
