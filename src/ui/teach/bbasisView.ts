import { bBasisIntervalError } from '../../state/teach/analysis';
import type { AppState } from '../../state/types';
import type { BBasisInput } from '../../worker/jobs/bbasis';
import { appendElement, setValue } from '../dom';
import { subscript } from '../../text/number';
import { schemeParamsText } from '../format/scheme';
import type { View } from '../view';
import { createBBasisChart } from './bbasisViewChart';
import type { TeachContext } from './context';
import { createAnalysisJob } from './analysisJob';
import { labelledInput, messageLine, toggledSection } from './functionModeFields';
import { setFlag } from '../draw/domWrites';
import { locale, say, t } from '../../i18n/catalog';
import { coreErrorText } from '../../i18n/coreErrors';
import { endsFallbackMessage } from '../../worker/endsFallback';
import { propositionAReason } from '../format/propositionA';
import { tpReasonText } from '../format/reasons';
import { intervalText, localNumber } from '../format/localNumber';

/** Why the drawn mask's φ is totally positive, in the page's language, when its frame has come. */
const tpReason = (state: AppState): string | undefined => {
  const info = state.frame.result?.info;
  return info === undefined ? undefined : tpReasonText(info.totalPositivity);
};


/** Rounding-sized errors pass: the basis is computed exactly up to floating point. */
const TOLERANCE = 1e-9;

/**
 * Why the worker could not build the B-basis: English keeps the core's own words; another language says the core's
 * refusal by its kind, as it says why interpolated ends could not be had (the same refusals).
 */
export function bbasisRefusal(refusal: string): string {
  const said = coreErrorText(refusal);
  return said !== refusal || locale() === 'en' ? said : say(endsFallbackMessage(refusal));
}

/**
 * Whether every b_i ≥ 0, said so that it never reads as a contradiction: a smallest value below zero but within
 * rounding is zero, and is named as rounding.
 */
export function nonNegativeText(minimum: number): string {
  if (minimum >= 0) return t('teach.bbasis.nonNegative', { min: localNumber(minimum, 2) });
  if (minimum >= -TOLERANCE) return t('teach.bbasis.rounding', { min: localNumber(minimum, 2), tolerance: localNumber(TOLERANCE) });
  return t('teach.bbasis.negative', { min: localNumber(minimum, 2) });
}

/** The B-basis panel: for the current φ and integer [α, β], the shifted φ and the blending B-basis with its checks. */
export function createBBasisView(container: HTMLElement, context: TeachContext): View {
  const doc = container.ownerDocument;
  const { toggle, body } = toggledSection(container, 'analysis-bbasis', t('teach.bbasis.name'), t('teach.bbasisView.blendingBBasis'));
  appendElement('p', body, 'analysis-explanation', t('teach.bbasisView.explanation'));
  const interval = appendElement('div', body, 'analysis-interval');
  const alpha = labelledInput(interval, 'α', 'number');
  const beta = labelledInput(interval, 'β', 'number');
  alpha.step = beta.step = '1';
  const message = messageLine(body, 'bbasis-message');
  const chartBox = appendElement('div', body, 'chart analysis-chart');
  const chart = createBBasisChart(chartBox);
  const checks = appendElement('ul', body, 'analysis-checks');
  checks.setAttribute('aria-label', t('teach.bbasisView.bBasisChecks'));

  const job = createAnalysisJob(context, 'analysis/bbasis', 'bbasis', t('teach.bbasisView.theBBasisCannot'), () => show(context.getState()), bbasisRefusal);
  let fieldError = '';

  const send = (event: Event, on: boolean) => {
    const a = alpha.valueAsNumber;
    const b = beta.valueAsNumber;
    const error = bBasisIntervalError(a, b);
    fieldError = error ?? '';
    const { bbasis } = context.getState().teach.analysis;
    context.dispatch({ type: 'analysis/setBBasis', on, alpha: error ? bbasis.alpha : a, beta: error ? bbasis.beta : b }, event);
    show(context.getState());
  };
  toggle.addEventListener('change', (event) => send(event, toggle.checked));
  alpha.addEventListener('change', (event) => send(event, toggle.checked));
  beta.addEventListener('change', (event) => send(event, toggle.checked));

  function show(state: AppState): void {
    const { output, error: jobError } = job;
    const problem = fieldError || jobError;
    message.textContent = problem;
    message.classList.toggle('error', problem !== '');
    if (jobError || output === null) {
      chart.clear(jobError ? t('teach.bbasisView.noBBasisFor') : t('teach.bbasisView.computingTheBBasis'));
      checks.replaceChildren();
      return;
    }
    const { alpha: a, beta: b } = state.teach.analysis.bbasis;
    chart.draw(output, t('teach.bbasis.chartName', { scheme: schemeParamsText(state.design.scheme), interval: intervalText(localNumber(a), localNumber(b)) }));
    const { n, L, propositionA } = output;
    const item = (text: string) => {
      const li = doc.createElement('li');
      li.textContent = text;
      return li;
    };
    const ok = (error: number) => t(error <= TOLERANCE ? 'teach.bbasis.verdict.holds' : 'teach.bbasis.verdict.fails');
    const worst = propositionA.worst;
    checks.replaceChildren(
      item(t('teach.bbasis.count', { n: String(n), b: String(b), a: a < 0 ? `(${a})` : String(a), L: String(L) })),
      item(t('teach.bbasis.partition', { ok: ok(output.partitionError), error: localNumber(output.partitionError, 2) })),
      item(
        t('teach.bbasis.endPoints', { first: subscript(0), last: subscript(n - 1), ok: ok(output.endPointError), error: localNumber(output.endPointError, 2) }),
      ),
      item(nonNegativeText(output.minimum)),
      item(
        t('teach.bbasis.propositionA', { verdict: t(`teach.bbasis.verdict.${propositionA.verdict}`) }) +
          (worst && !propositionA.holds ? `; inf b${subscript(worst.i)}/b${subscript(worst.j)} ${propositionA.verdict === 'fails' ? '=' : '≤'} ${localNumber(worst.inf)}.` : '.') +
          ` ${propositionAReason(propositionA, tpReason(state))}`,
      ),
    );
  }

  return {
    render(state) {
      const { bbasis } = state.teach.analysis;
      toggle.checked = bbasis.on;
      setFlag(body, 'hidden', !bbasis.on);
      if (doc.activeElement !== alpha && !fieldError) setValue(alpha, String(bbasis.alpha));
      if (doc.activeElement !== beta && !fieldError) setValue(beta, String(bbasis.beta));
      if (!bbasis.on) return;
      const input: BBasisInput = { scheme: state.design.scheme, alpha: bbasis.alpha, beta: bbasis.beta };
      job.send(input);
      show(state);
    },
  };
}
