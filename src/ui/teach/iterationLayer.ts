import { select } from 'd3-selection';
import type { AppState, Design } from '../../state/types';
import { setAttr } from '../draw/domWrites';
import { createInputsMemo } from '../draw/inputsMemo';
import { dotsPath, polygonPath, polylinePath } from '../editor/paths';
import type { View } from '../view';
import type { TeachContext } from './context';
import { t } from '../../i18n/catalog';

/** The level-k polygon as a flat array, or null while the job has not answered for this design. */
export function polygonAt(state: AppState, level: number): ArrayLike<number> | null {
  if (level === 0) return state.design.points.flat();
  const { polygons, polygonsFor } = state.teach.lessons.iterations;
  return polygonsFor === state.design ? (polygons[level - 1] ?? null) : null;
}

/** The polygons to draw for level k: levels 0 … k, or k alone; the last is the current one. */
export function shownLevels(level: number, alone: boolean): number[] {
  return alone ? [level] : Array.from({ length: level + 1 }, (_, k) => k);
}

/**
 * One editor's iterations: the level-k polygon over the limit curve, with its points, and the earlier levels
 * fainter (or k alone), computed by the teaching worker on `channel` and kept in the store, so that Export SVG
 * draws the same polygons.
 */
export function createIterationLayer(context: TeachContext, channel = 'iterations'): View {
  const layer = select(context.editor.dataLayer('iterations', 'over'));
  const earlier = layer.append('path').attr('class', 'iteration-line iteration-earlier').attr('vector-effect', 'non-scaling-stroke');
  const path = layer.append('path').attr('class', 'iteration-line').attr('vector-effect', 'non-scaling-stroke');
  const points = layer.append('path').attr('class', 'iteration-points').attr('vector-effect', 'non-scaling-stroke');
  const [earlierNode, pathNode, pointsNode] = [earlier.node()!, path.node()!, points.node()!];
  const inputs = createInputsMemo();
  let askedFor: { design: Design; last: number } | null = null;
  let answered: { design: Design; last: number } | null = null;

  function request(state: AppState): void {
    const { design } = state;
    const { last, polygonsFor } = state.teach.lessons.iterations;
    // Asked already, unless the store dropped the answer (the panel emptied and refilled).
    if (askedFor !== null && askedFor.design === design && askedFor.last === last && (polygonsFor === design || askedFor !== answered)) return;
    const asked = (askedFor = { design, last });
    const input = { schemes: [design.scheme], points: Float64Array.from(design.points.flat()), closed: design.closed, ends: design.ends, level: last, phiLevel: 0, polygons: last };
    context.jobs.run(channel, 'sweep', input, (result) => {
      answered = asked;
      context.dispatch({ type: 'lessons/polygonsComputed', design, polygons: result.ok ? (result.output[0]?.levels ?? []) : [] });
      if (result.ok) context.dispatch({ type: 'notices/resolve', cause: channel });
      else context.dispatch({ type: 'notices/notify', kind: 'warning', text: t('teach.iterations.failed', { error: result.error }), cause: channel });
    });
  }

  function draw(state: AppState): void {
    const { shown, level, alone, hideLimit: hidden } = state.teach.lessons.iterations;
    const { design } = state;
    context.editor.setCurveHidden(shown && hidden);
    if (!shown) {
      for (const node of [earlierNode, pathNode, pointsNode]) setAttr(node, 'd', '');
      return;
    }
    const levels = shownLevels(level, alone);
    const current = polygonAt(state, level);
    const before = levels.slice(0, -1).map((k) => (k === 0 ? polygonPath(design.points, design.closed) : polylinePath(polygonAt(state, k) ?? [], design.closed)));
    setAttr(earlierNode, 'd', before.join(''));
    setAttr(pathNode, 'd', current === null ? '' : level === 0 ? polygonPath(design.points, design.closed) : polylinePath(current, design.closed));
    // The points of a level, as the papers mark them; beyond a few hundred they would only blacken the line.
    setAttr(pointsNode, 'd', current !== null && current.length <= 800 ? dotsPath(current) : '');
  }

  return {
    render(state) {
      const { iterations } = state.teach.lessons;
      if (!inputs.changed([iterations, state.design])) return;
      if (iterations.shown) request(state);
      draw(state);
    },
  };
}
