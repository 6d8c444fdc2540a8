import { select } from 'd3-selection';
import type { AppState, Design } from '../../state/types';
import { setAttr, setFlag, setText } from '../draw/domWrites';
import { createInputsMemo } from '../draw/inputsMemo';
import type { View } from '../view';
import { dotsPath, polygonPath, polylinePath } from '../editor/paths';
import { appendElement, block, labelledCheckbox, textButton } from '../dom';
import type { TeachContext } from './context';

/** Time each level stays on screen while playing. */
const STEP_MS = 900;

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
 * The subdivision levels 0 … last of the live design, one at a time, converging to the limit curve (Figs. 2–3).
 * The level-k polygon is drawn over the limit curve, with its points; "Hide the limit curve" leaves the polygons,
 * and "Show each level alone" drops the earlier levels (otherwise drawn fainter), as the papers' panels do.
 */
export function createIterations(container: HTMLElement, context: TeachContext): View {
  appendElement('h3', container, undefined, 'Iterations');
  const row = block(container, 'iteration-controls');
  const show = labelledCheckbox(row, 'Show iterations');
  show.addEventListener('change', (event) => context.dispatch({ type: 'lessons/showIterations', shown: show.checked }, event));
  const previous = textButton(row, 'Previous level', 'iteration-step', (event) => context.dispatch({ type: 'lessons/stepLevel', by: -1 }, event));
  const next = textButton(row, 'Next level', 'iteration-step', (event) => context.dispatch({ type: 'lessons/stepLevel', by: 1 }, event));
  const play = textButton(row, 'Play', 'iteration-play', (event) => {
    const playing = context.getState().teach.lessons.iterations.playing;
    context.dispatch({ type: 'lessons/setPlaying', playing: !playing }, event);
  });
  const options = block(container, 'iteration-options');
  const hideLimit = labelledCheckbox(options, 'Hide the limit curve');
  const alone = labelledCheckbox(options, 'Show each level alone');
  hideLimit.addEventListener('change', (event) => context.dispatch({ type: 'lessons/setHideLimit', hide: hideLimit.checked }, event));
  alone.addEventListener('change', (event) => context.dispatch({ type: 'lessons/setAlone', alone: alone.checked }, event));
  const readout = block(container, 'iteration-readout', 'p');
  readout.setAttribute('aria-live', 'polite');

  const layer = select(context.editor.dataLayer('iterations', 'over'));
  const earlier = layer.append('path').attr('class', 'iteration-line iteration-earlier').attr('vector-effect', 'non-scaling-stroke');
  const path = layer.append('path').attr('class', 'iteration-line').attr('vector-effect', 'non-scaling-stroke');
  const points = layer.append('path').attr('class', 'iteration-points').attr('vector-effect', 'non-scaling-stroke');
  const [earlierNode, pathNode, pointsNode] = [earlier.node()!, path.node()!, points.node()!];
  const inputs = createInputsMemo();

  let timer: ReturnType<typeof setInterval> | null = null;
  let askedFor: { design: Design; last: number } | null = null;

  function request(state: AppState): void {
    const { design } = state;
    const { last } = state.teach.lessons.iterations;
    if (askedFor !== null && askedFor.design === design && askedFor.last === last) return;
    askedFor = { design, last };
    const input = { schemes: [design.scheme], points: Float64Array.from(design.points.flat()), closed: design.closed, ends: design.ends, level: last, phiLevel: 0, polygons: last };
    context.jobs.run('iterations', 'sweep', input, (result) => {
      // In the store, so that Export SVG draws the same polygons.
      context.dispatch({ type: 'lessons/polygonsComputed', design, polygons: result.ok ? (result.output[0]?.levels ?? []) : [] });
      if (result.ok) context.dispatch({ type: 'resolve', cause: 'iterations' });
      else context.dispatch({ type: 'notify', kind: 'warning', text: `The iterations could not be computed: ${result.error}`, cause: 'iterations' });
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

  function showReadout(state: AppState): void {
    const { shown, level, last, hideLimit: hidden } = state.teach.lessons.iterations;
    const limit = hidden ? 'the limit curve is hidden' : 'the limit curve is drawn under it';
    setText(readout, shown ? `Level ${level} of ${last}: ${level === 0 ? 'the control polygon' : `${polygonCount(state, level)} points`}; ${limit}.` : '');
  }

  function syncTimer(playing: boolean): void {
    if (playing && timer === null) timer = setInterval(() => context.dispatch({ type: 'lessons/stepLevel', by: 1, wrap: true }), STEP_MS);
    if (!playing && timer !== null) {
      clearInterval(timer);
      timer = null;
    }
  }

  function polygonCount(state: AppState, level: number): string {
    const polygon = polygonAt(state, level);
    return polygon === null ? '…' : String(polygon.length / 2);
  }

  return {
    render(state) {
      const { iterations } = state.teach.lessons;
      if (!inputs.changed([iterations, state.design])) return;
      const { shown, level, last, playing } = iterations;
      setFlag(show, 'checked', shown);
      setFlag(hideLimit, 'checked', iterations.hideLimit);
      setFlag(alone, 'checked', iterations.alone);
      setFlag(hideLimit, 'disabled', !shown);
      setFlag(alone, 'disabled', !shown);
      setFlag(previous, 'disabled', !shown || level === 0);
      setFlag(next, 'disabled', shown && level === last);
      setText(play, playing ? 'Pause' : 'Play');
      setAttr(play, 'aria-pressed', String(playing));
      showReadout(state);
      syncTimer(playing);
      if (shown) request(state);
      draw(state);
    },
  };
}
