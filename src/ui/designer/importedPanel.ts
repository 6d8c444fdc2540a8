import { MAX_FIT_POINTS } from '../../core/budgets';
import { t } from '../../i18n/catalog';
import { fitRequest, type FitOutcome } from '../../state/actions/fitPolygon';
import type { Point } from '../../state/types';
import { createFitClient } from '../../worker/fit/fitClient';
import type { ImportedPath, ImportedSubpath } from '../../state/points/importedPath';
import type { AppState, Design } from '../../state/types';
import { setFlag, setText } from '../draw/domWrites';
import { block, labelFor, textButton, uniqueId } from '../dom';
import type { Dispatch, View } from '../view';
import { localDigits } from '../format/localNumber';

/** A fit's error as the user reads it: three significant digits, however small. */
export function formatError(error: number): string {
  return error === 0 ? '0' : localDigits(String(Number(error.toPrecision(3))));
}

/** A first guess at a good polygon size: two points per segment, at least 8. */
export function defaultCount(sub: ImportedSubpath): number {
  return Math.min(MAX_FIT_POINTS, Math.max(8, 2 * sub.segments));
}

function optionLabel(sub: ImportedSubpath, index: number): string {
  const text = t('curvesIn.subpathOption', { index: String(index + 1), count: sub.segments, closure: t(sub.closed ? 'curvesIn.closed' : 'curvesIn.open'), commands: sub.commands });
  return sub.source === undefined ? text : `${text}, ${sub.source}`;
}

const pairs = (xy: Float64Array): Point[] => Array.from({ length: xy.length / 2 }, (_, j) => [xy[2 * j]!, xy[2 * j + 1]!] as Point);

/** The design is measured again once it has been still this long (a slider dragged along h). */
const QUIET_MS = 300;

/**
 * Imported path: for an SVG path with curves or several subpaths, a chooser of its subpaths, the number of
 * control points and Fit control polygon (one undo step), Use its nodes, and the fit's error, measured again
 * against the imported curve when the design changes after it (h swept on the result).
 */
export function createImportedPanel(card: HTMLElement, dispatch: Dispatch): View {
  const doc = card.ownerDocument;
  const section = block(card, 'imported-path', 'section');
  const headingId = uniqueId('imported-heading');
  const heading = doc.createElement('h3');
  heading.id = headingId;
  heading.className = 'imported-heading';
  heading.textContent = t('curvesIn.heading');
  section.setAttribute('aria-labelledby', headingId);
  section.append(heading);
  const fields = block(section, 'imported-fields');
  const select = doc.createElement('select');
  select.id = uniqueId('imported-subpath');
  const selectField = block(fields, 'field');
  selectField.append(labelFor(select, t('curvesIn.subpath')), select);
  const count = doc.createElement('input');
  count.type = 'number';
  count.id = uniqueId('imported-count');
  count.min = '2';
  count.max = String(MAX_FIT_POINTS);
  count.step = '1';
  const countField = block(fields, 'field');
  countField.append(labelFor(count, t('curvesIn.count')), count);
  const help = block(section, 'imported-help', 'p');
  help.textContent = t('curvesIn.help');
  const actions = block(section, 'points-actions');
  // The fit and the measure each in a worker of their own: a measure never stops a fit.
  const fits = createFitClient();
  const measures = createFitClient();
  const fit = textButton(actions, t('curvesIn.fit'), 'imported-fit', () => {
    if (latest === null) return;
    const n = Number(count.value);
    const request = fitRequest(latest.design, latest.designer.imported, n);
    if ('error' in request) {
      dispatch({ type: 'points/fitPolygon', n, subpath: latest.designer.imported?.chosen ?? -1, outcome: { ok: false, error: request.error } });
      return;
    }
    fit.disabled = true;
    fit.setAttribute('aria-busy', 'true');
    void fits.run('fit', request.input).then((response) => {
      if (response === null) return;
      fit.disabled = false;
      fit.removeAttribute('aria-busy');
      const outcome: FitOutcome = response.ok
        ? { ok: true, points: pairs(response.output.points), iterations: response.output.iterations, maxError: response.output.maxError }
        : { ok: false, error: response.error };
      dispatch({ type: 'points/fitPolygon', n, subpath: request.subpath, outcome });
    });
  });
  fit.type = 'button';
  textButton(actions, t('curvesIn.useNodes'), 'imported-nodes', (event) => {
    const state = latest;
    const sub = state?.designer.imported?.subpaths[state.designer.imported.chosen];
    if (sub === undefined) return;
    dispatch({ type: 'design/setPoints', points: sub.nodes, closed: sub.closed }, event);
  });
  textButton(actions, t('curvesIn.clear'), 'imported-forget', (event) => dispatch({ type: 'designer/forgetPath' }, event));
  const report = block(section, 'imported-report', 'p');
  report.setAttribute('role', 'status');
  const now = block(section, 'imported-now', 'p');
  select.addEventListener('change', (event) => dispatch({ type: 'designer/chooseSubpath', index: Number(select.value) }, event));

  let latest: AppState | null = null;
  let shownPath: ImportedPath | null = null;
  let shownChoice = -1;
  let measured: Design | null = null;
  let timer: ReturnType<typeof setTimeout> | null = null;

  /** The current design's distance from the imported curve, once it is still. */
  function measure(): void {
    timer = null;
    const state = latest;
    const path = state?.designer.imported;
    const sub = path?.subpaths[path.chosen];
    if (state === null || sub === undefined) return;
    measured = state.design;
    const { design } = state;
    if (design.closed !== sub.closed) {
      setText(now, '');
      return;
    }
    const input = { samples: sub.samples, points: Float64Array.from(design.points.flat()), scheme: design.scheme, closed: design.closed, ends: design.ends };
    void measures.run('distance', input).then((response) => {
      if (response === null || latest?.design !== design) return;
      setText(now, response.ok ? t('curvesIn.fitNow', { error: formatError(response.output) }) : '');
    });
  }

  return {
    render(state) {
      latest = state;
      const { imported, fit: last } = state.designer;
      setFlag(section, 'hidden', imported === null);
      if (imported === null) {
        shownPath = null;
        return;
      }
      if (imported !== shownPath) {
        select.replaceChildren(...imported.subpaths.map((sub, i) => {
          const option = doc.createElement('option');
          option.value = String(i);
          option.textContent = optionLabel(sub, i);
          return option;
        }));
        setFlag(selectField, 'hidden', imported.subpaths.length < 2);
      }
      if (imported !== shownPath || imported.chosen !== shownChoice) {
        select.value = String(imported.chosen);
        count.value = String(defaultCount(imported.subpaths[imported.chosen]!));
        shownPath = imported;
        shownChoice = imported.chosen;
      }
      const current = last !== null && last.subpath === imported.chosen;
      setText(report, current ? t('curvesIn.fitDone', { n: String(last.n), index: String(last.subpath + 1), error: formatError(last.maxError), iterations: String(last.iterations) }) : '');
      if (!current) {
        setText(now, '');
        measured = null;
      } else if (state.design !== measured) {
        if (timer !== null) clearTimeout(timer);
        timer = setTimeout(measure, QUIET_MS);
      }
    },
  };
}
