import { makeMask } from '../../schemes/index';
import { scaleLinear } from 'd3-scale';
import { line } from 'd3-shape';
import { type Samples, supportLength } from '../../core/index';
import type { Scheme } from '../../state/types';
import type { CascadeOutput } from '../../worker/jobs/cascade';
import { setFlag } from '../draw/domWrites';
import type { View } from '../view';
import { appendElement, block, labelledCheckbox } from '../dom';
import { createChartAxes } from '../charts/chartAxes';
import { createChartFrame, PLOT } from '../charts/chartFrame';
import { drawLegend } from '../charts/legend';
import type { TeachContext } from './context';
import { t } from '../../i18n/catalog';
import { MAX_CASCADE_SHOWN_LEVEL, MAX_CASCADE_SHOWN_SAMPLES } from '../../core/budgets';
import { localDigits, localNumber } from '../format/localNumber';

/** The levels 1 … J the view computes: as many as fit MAX_CASCADE_SHOWN_SAMPLES on [0, L], at most MAX_CASCADE_SHOWN_LEVEL. */
function cascadeLevels(scheme: Scheme): number {
  const mask = makeMask(scheme);
  const L = supportLength(mask);
  let levels = 1;
  while (levels < MAX_CASCADE_SHOWN_LEVEL && L * mask.dilation ** (levels + 1) <= MAX_CASCADE_SHOWN_SAMPLES) levels++;
  return levels;
}

/** What the view says about the errors: uniform convergence, the jump case (§8), or a cascade that does not converge. */
export function cascadeMessage(output: CascadeOutput): string {
  const { errors, l1Errors } = output;
  const last = errors.length - 1;
  const max = localNumber(Number(errors[last]!.toPrecision(3)));
  const l1 = localNumber(Number(l1Errors[last]!.toPrecision(3)));
  if (output.verdict === 'uniform') {
    const ratio = last > 0 ? errors[last]! / errors[last - 1]! : 1;
    return t('teach.cascade.uniform', { max, level: String(last + 1), ratio: localNumber(Number(ratio.toPrecision(2))) });
  }
  if (output.discontinuous) {
    return t('teach.cascade.discontinuous', { l1, level: String(last + 1), max });
  }
  return t('teach.cascade.notDecreasing', { max, level: String(last + 1) });
}

/** The cascade view (§8): the iterates at levels 1 … J against the exact φ, with the maximum error at each level. */
export function createCascadeView(container: HTMLElement, context: TeachContext): View {
  const doc = container.ownerDocument;
  appendElement('h3', container, undefined, t('teach.cascadeView.cascade'));
  const show = labelledCheckbox(container, t('teach.cascadeView.showCascade'));
  show.addEventListener('change', (event) => context.dispatch({ type: 'lessons/showCascade', shown: show.checked }, event));

  const body = block(container, 'cascade-body');
  const { svg, params, plot, below, setExtraHeight } = createChartFrame(block(body, 'chart cascade-chart-box'), t('teach.cascadeView.cascadeIterates'), t('teach.cascadeView.cascade'));
  svg.classed('cascade-chart', true);
  const axes = createChartAxes(plot, { x: 'x', y: 'φ(x)' });
  const iterateGroup = plot.append('g').attr('class', 'cascade-iterates');
  const exactGroup = plot.append('g').attr('class', 'cascade-exact');
  const legend = below.append('g').attr('class', 'chart-legend');
  const message = block(body, 'cascade-message', 'p');
  message.setAttribute('role', 'status');
  const table = doc.createElement('table');
  table.className = 'data-table cascade-table';
  table.createCaption().textContent = t('teach.cascadeView.maximumAndLError');
  const headRow = table.createTHead().insertRow();
  for (const text of [t('teach.cascadeView.level'), t('teach.cascadeView.maxIterate'), t('teach.cascadeView.l1Error')]) {
    const cell = doc.createElement('th');
    cell.scope = 'col';
    cell.textContent = text;
    headRow.append(cell);
  }
  const rows = table.createTBody();
  body.append(table);

  let asked = '';

  function draw(result: CascadeOutput): void {
    const { exact, iterates, discontinuous } = result;
    let low = 0;
    let high = 0;
    for (const samples of [exact, ...iterates]) for (const y of samples.y) [low, high] = [Math.min(low, y), Math.max(high, y)];
    const right = exact.x[exact.x.length - 1] ?? 1;
    const x = scaleLinear().domain([0, right]).range([PLOT.left, PLOT.right]);
    const y = scaleLinear().domain([low, high === low ? low + 1 : high]).nice().range([PLOT.bottom, PLOT.top]);
    axes.draw({ x, y, ...(right <= 12 && Number.isInteger(right) ? { xTicks: Array.from({ length: right + 1 }, (_, i) => i) } : {}) });
    params.text(`levels 1 … ${iterates.length}`);
    const path = (samples: Samples) => line<number>().x((i) => x(samples.x[i]!)).y((i) => y(samples.y[i]!))(Array.from(samples.x, (_, i) => i));
    iterateGroup
      .selectAll<SVGPathElement, Samples>('path')
      .data(iterates)
      .join('path')
      .attr('class', (_, level) => `cascade-iterate cascade-level-${Math.min(level + 1, 4)}`)
      .attr('d', path);
    // A discontinuous φ is drawn as its exact points only: a line through them would invent values at the jumps.
    exactGroup.selectAll('path').data(discontinuous ? [] : [exact]).join('path').attr('class', 'cascade-exact-line').attr('d', path);
    const dots = discontinuous ? Array.from(exact.x, (_, i) => i).filter((i) => i % Math.max(1, Math.floor(exact.x.length / 128)) === 0) : [];
    exactGroup.selectAll('circle').data(dots).join('circle').attr('class', 'cascade-exact-point').attr('r', 1.8).attr('cx', (i) => x(exact.x[i]!)).attr('cy', (i) => y(exact.y[i]!));
    setExtraHeight(
      drawLegend(legend, [
        { label: t('teach.cascade.iterates', { count: iterates.length }), className: 'cascade-iterate cascade-level-4' },
        discontinuous ? { label: t('teach.cascadeView.exactDotsNotJoined'), className: 'cascade-exact-line legend-dots' } : { label: t('teach.cascade.exact'), className: 'cascade-exact-line' },
      ]),
    );
    message.textContent = cascadeMessage(result);
    rows.replaceChildren();
    result.errors.forEach((error, index) => {
      const row = rows.insertRow();
      row.insertCell().textContent = String(index + 1);
      row.insertCell().textContent = localDigits(error.toPrecision(3));
      row.insertCell().textContent = localDigits(result.l1Errors[index]!.toPrecision(3));
    });
  }

  return {
    render(state) {
      const shown = state.teach.lessons.cascade;
      setFlag(show, 'checked', shown);
      setFlag(body, 'hidden', !shown);
      if (!shown) return;
      const key = JSON.stringify(state.design.scheme);
      if (key === asked) return;
      asked = key;
      let levels;
      try {
        levels = cascadeLevels(state.design.scheme);
      } catch {
        message.textContent = t('teach.cascadeView.thisSchemeHasNo');
        return;
      }
      message.textContent = t('teach.cascadeView.computingTheCascade');
      context.jobs.run('cascade', 'cascade', { scheme: state.design.scheme, levels }, (result) => {
        if (!result.ok) {
          message.textContent = t('teach.cascade.failed', { error: result.error });
          return;
        }
        draw(result.output);
      });
    },
  };
}
