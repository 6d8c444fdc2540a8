import { makeMask } from '../../schemes/index';
import { select } from 'd3-selection';
import { sweepOverlays } from '../../state/figures/sweep';
import { phiLevel, sampleLevel } from '../../state/level';
import { schemeError } from '../../state/params';
import type { OverlaySpec } from '../../state/teach/lessons';
import { distinctOverlays } from '../../state/teach/shownOverlays';
import type { AppState } from '../../state/types';
import { specClass } from '../charts/overlays';
import { polylinePath } from '../editor/paths';
import { createInputsMemo } from '../draw/inputsMemo';
import type { View } from '../view';
import type { TeachContext } from './context';
import { t } from '../../i18n/catalog';

/** Fewest points an overlay curve is drawn with; closed curves get n·M^J of them. */
const OVERLAY_POINTS = 512;

/** The overlays now asked for: the user's sweep of h when on, else the figure's. */
export function activeOverlays(state: AppState): readonly OverlaySpec[] {
  const { sweep, overlays } = state.teach.lessons;
  return sweep === null ? overlays : sweepOverlays(state.design.scheme, sweep);
}

/** Every reference series to compute for the current polygon: the pins, then the figure's or the sweep's series. */
export function referenceSpecs(state: AppState): readonly OverlaySpec[] {
  return [...state.teach.lessons.pins, ...activeOverlays(state)];
}

/**
 * The reference curves of one editor (its pins, its figure's or sweep's series), computed by the teaching worker on
 * the current polygon and drawn in the editor's 'compare' layer; a series that is the live scheme is the live curve
 * and is not drawn again. `channel` keeps each editor's jobs apart; `cause` names the notice of a failed job.
 */
export function createOverlayLayer(context: TeachContext, channel = 'overlays', cause = 'overlays'): View {
  const layer = select(context.editor.dataLayer('compare'));
  let asked = '';
  // The key of the newest answer delivered: a store that dropped it (the panel emptied and refilled) is asked again.
  let answered = '';
  const inputs = createInputsMemo();
  // Whether the newest job sent asked for any series: its answer may still be on its way.
  let askedForSeries = false;

  function request(state: AppState): void {
    const { design } = state;
    const specs = referenceSpecs(state).filter((spec) => schemeError(spec.scheme) === null);
    // With nothing to overlay, a job is needed only to clear old series or to outdate a job that asked for some;
    // otherwise every drag step would send one and dispatch its empty answer.
    if (specs.length === 0 && !askedForSeries && state.teach.lessons.computed.length === 0) return;
    askedForSeries = specs.length > 0;
    const key = JSON.stringify([specs, design.points, design.closed, design.ends]);
    if (key === asked && !(answered === key && state.teach.lessons.computed.length === 0 && specs.length > 0)) return;
    asked = key;
    let mask;
    try {
      mask = makeMask(design.scheme);
    } catch {
      return;
    }
    const input = {
      schemes: specs.map((spec) => spec.scheme),
      points: Float64Array.from(design.points.flat()),
      closed: design.closed,
      ends: design.ends,
      level: sampleLevel(design, mask, OVERLAY_POINTS),
      phiLevel: phiLevel(mask),
    };
    context.jobs.run(channel, 'sweep', input, (result) => {
      if (!result.ok) {
        context.dispatch({ type: 'notices/notify', kind: 'warning', text: t('teach.overlays.failed', { error: result.error }), cause });
        context.dispatch({ type: 'lessons/overlaysComputed', series: [] });
        return;
      }
      context.dispatch({ type: 'notices/resolve', cause });
      answered = key;
      const series = result.output.map((item, index) => ({ ...specs[index]!, curve: item.curve, closed: design.closed, phi: item.phi, mask: item.mask }));
      context.dispatch({ type: 'lessons/overlaysComputed', series });
    });
  }

  return {
    render(state) {
      const { pins, computed, sweep, overlays } = state.teach.lessons;
      if (!inputs.changed([pins, computed, sweep, overlays, state.design])) return;
      request(state);
      layer
        .selectAll<SVGPathElement, (typeof computed)[number]>('path')
        .data(distinctOverlays(computed, state.design.scheme))
        .join((enter) => enter.append('path').attr('vector-effect', 'non-scaling-stroke'))
        .attr('class', (series) => specClass(series))
        .attr('d', (series) => polylinePath(series.curve, series.closed));
    },
  };
}
