import type { AppState } from '../../state/types';
import { setAttr, setFlag, setText } from '../draw/domWrites';
import { createInputsMemo } from '../draw/inputsMemo';
import type { View } from '../view';
import { appendElement, block, labelledCheckbox, textButton } from '../dom';
import type { TeachContext } from './context';
import { createIterationLayer, polygonAt } from './iterationLayer';

export { polygonAt, shownLevels } from './iterationLayer';

/** Time each level stays on screen while playing. */
const STEP_MS = 900;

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

  const layer = createIterationLayer(context);
  const inputs = createInputsMemo();
  let timer: ReturnType<typeof setInterval> | null = null;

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
      layer.render(state, null);
    },
  };
}
