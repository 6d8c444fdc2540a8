import { select } from 'd3-selection';
import type { AppState, Design } from '../../state/types';
import type { View } from '../view';
import { polygonPath, polylinePath } from '../editor/paths';
import { block, textButton } from './buttons';
import type { TeachContext } from './context';

/** Time each level stays on screen while playing. */
const STEP_MS = 900;

/** The subdivision levels 0 … last of the live design, one at a time, converging to the limit curve (Figs. 2–3). */
export function createIterations(container: HTMLElement, context: TeachContext): View {
  const heading = container.ownerDocument.createElement('h3');
  heading.textContent = 'Iterations';
  container.append(heading);
  const row = block(container, 'iteration-controls');
  const showField = block(row, 'check');
  const show = showField.ownerDocument.createElement('input');
  show.type = 'checkbox';
  show.id = 'ripplet-show-iterations';
  const showLabel = showField.ownerDocument.createElement('label');
  showLabel.htmlFor = show.id;
  showLabel.textContent = 'Show iterations';
  showField.append(show, showLabel);
  show.addEventListener('change', (event) => context.dispatch({ type: 'lessons/showIterations', shown: show.checked }, event));
  const previous = textButton(row, 'Previous level', 'iteration-step', (event) => context.dispatch({ type: 'lessons/stepLevel', by: -1 }, event));
  const next = textButton(row, 'Next level', 'iteration-step', (event) => context.dispatch({ type: 'lessons/stepLevel', by: 1 }, event));
  const play = textButton(row, 'Play', 'iteration-play', (event) => {
    const playing = context.getState().teach.lessons.iterations.playing;
    context.dispatch({ type: 'lessons/setPlaying', playing: !playing }, event);
  });
  const readout = block(container, 'iteration-readout', 'p');
  readout.setAttribute('aria-live', 'polite');

  const layer = select(context.editor.dataLayer('iterations'));
  const path = layer.append('path').attr('class', 'iteration-line').attr('vector-effect', 'non-scaling-stroke');

  let timer: ReturnType<typeof setInterval> | null = null;
  let polygons: readonly Float64Array[] = [];
  let askedFor: { design: Design; last: number } | null = null;
  let answeredFor: Design | null = null;

  function request(state: AppState): void {
    const { design } = state;
    const { last } = state.teach.lessons.iterations;
    if (askedFor !== null && askedFor.design === design && askedFor.last === last) return;
    askedFor = { design, last };
    const points = Float64Array.from(design.points.flat());
    const input = { schemes: [design.scheme], points, closed: design.closed, ends: design.ends, level: last, phiLevel: 0, polygons: last };
    context.jobs.run('iterations', 'sweep', input, (result) => {
      polygons = result.ok ? (result.output[0]?.levels ?? []) : [];
      answeredFor = design;
      if (!result.ok) context.dispatch({ type: 'notify', kind: 'warning', text: `The iterations could not be computed: ${result.message}` });
      draw(context.getState());
    });
  }

  function draw(state: AppState): void {
    const { shown, level } = state.teach.lessons.iterations;
    const { design } = state;
    if (!shown) {
      path.attr('d', '');
      return;
    }
    if (level === 0) path.attr('d', polygonPath(design.points, design.closed));
    else path.attr('d', answeredFor === design && polygons[level - 1] ? polylinePath(polygons[level - 1]!, design.closed) : '');
  }

  function syncTimer(playing: boolean): void {
    if (playing && timer === null) timer = setInterval(() => context.dispatch({ type: 'lessons/stepLevel', by: 1, wrap: true }), STEP_MS);
    if (!playing && timer !== null) {
      clearInterval(timer);
      timer = null;
    }
  }

  return {
    render(state) {
      const { shown, level, last, playing } = state.teach.lessons.iterations;
      show.checked = shown;
      previous.disabled = !shown || level === 0;
      next.disabled = shown && level === last;
      play.textContent = playing ? 'Pause' : 'Play';
      play.setAttribute('aria-pressed', String(playing));
      readout.textContent = shown ? `Level ${level} of ${last}: ${level === 0 ? 'the control polygon' : `${polygonCount(state, level)} points`}; the limit curve is drawn in full.` : '';
      syncTimer(playing);
      if (shown) request(state);
      draw(state);
    },
  };

  function polygonCount(state: AppState, level: number): string {
    const polygon = answeredFor === state.design ? polygons[level - 1] : undefined;
    return polygon === undefined ? '…' : String(polygon.length / 2);
  }
}
