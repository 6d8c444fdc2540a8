import type { AppState } from '../../state/types';
import { setAttr, setFlag, setText } from '../draw/domWrites';
import { createInputsMemo } from '../draw/inputsMemo';
import type { View } from '../view';
import { appendElement, block, labelledCheckbox, textButton } from '../dom';
import type { TeachContext } from './context';
import { createIterationLayer, polygonAt } from './iterationLayer';
import { t } from '../../i18n/catalog';

export { polygonAt, shownLevels } from './iterationLayer';

/** Time each level stays on screen while playing. */
const STEP_MS = 900;

/**
 * The subdivision levels 0 … last of the live design, one at a time, converging to the limit curve (Figs. 2–3).
 * The level-k polygon is drawn over the limit curve, with its points; "Hide the limit curve" leaves the polygons,
 * and "Show each level alone" drops the earlier levels (otherwise drawn fainter), as the papers' panels do.
 */
export function createIterations(container: HTMLElement, context: TeachContext): View {
  appendElement('h3', container, undefined, t('teach.iterations.iterations'));
  const row = block(container, 'iteration-controls');
  const show = labelledCheckbox(row, t('teach.iterations.showIterations'));
  show.addEventListener('change', (event) => context.dispatch({ type: 'lessons/showIterations', shown: show.checked }, event));
  const previous = textButton(row, t('teach.iterations.previousLevel'), 'iteration-step', (event) => context.dispatch({ type: 'lessons/stepLevel', by: -1 }, event));
  const next = textButton(row, t('teach.iterations.nextLevel'), 'iteration-step', (event) => context.dispatch({ type: 'lessons/stepLevel', by: 1 }, event));
  const play = textButton(row, t('teach.iterations.play'), 'iteration-play', (event) => {
    const playing = context.getState().teach.lessons.iterations.playing;
    context.dispatch({ type: 'lessons/setPlaying', playing: !playing }, event);
  });
  const options = block(container, 'iteration-options');
  const hideLimit = labelledCheckbox(options, t('teach.iterations.hideTheLimitCurve'));
  const alone = labelledCheckbox(options, t('teach.iterations.showEachLevelAlone'));
  hideLimit.addEventListener('change', (event) => context.dispatch({ type: 'lessons/setHideLimit', hide: hideLimit.checked }, event));
  alone.addEventListener('change', (event) => context.dispatch({ type: 'lessons/setAlone', alone: alone.checked }, event));
  const readout = block(container, 'iteration-readout', 'p');
  readout.setAttribute('aria-live', 'polite');

  const layer = createIterationLayer(context);
  const inputs = createInputsMemo();
  let timer: ReturnType<typeof setInterval> | null = null;

  function showReadout(state: AppState): void {
    const { shown, level, last, hideLimit: hidden } = state.teach.lessons.iterations;
    const limit = hidden ? t('teach.iterations.limitHidden') : t('teach.iterations.limitDrawn');
    setText(readout, shown ? t('teach.iterations.readout', { level: String(level), last: String(last), what: level === 0 ? t('teach.iterations.theControlPolygon') : t('teach.iterations.points', { count: polygonCount(state, level) }), limit }) : '');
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
      setText(play, playing ? t('teach.iterations.pause') : t('teach.iterations.play'));
      setAttr(play, 'aria-pressed', String(playing));
      showReadout(state);
      syncTimer(playing);
      layer.render(state, null);
    },
  };
}
