import { select } from 'd3-selection';
import type { AppState, Design } from '../../state/types';
import { setAttr, setFlag, setText } from '../draw/domWrites';
import { createInputsMemo } from '../draw/inputsMemo';
import type { View } from '../view';
import { polygonPath, polylinePath } from '../editor/paths';
import { block, textButton } from '../dom';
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
  const pathNode = path.node()!;
  const inputs = createInputsMemo();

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
      if (!result.ok) context.dispatch({ type: 'notify', kind: 'warning', text: `The iterations could not be computed: ${result.error}` });
      const now = context.getState();
      showReadout(now);
      draw(now);
    });
  }

  function draw(state: AppState): void {
    const { shown, level } = state.teach.lessons.iterations;
    const { design } = state;
    if (!shown) {
      setAttr(pathNode, 'd', '');
      return;
    }
    if (level === 0) setAttr(pathNode, 'd', polygonPath(design.points, design.closed));
    else setAttr(pathNode, 'd', answeredFor === design && polygons[level - 1] ? polylinePath(polygons[level - 1]!, design.closed) : '');
  }

  function showReadout(state: AppState): void {
    const { shown, level, last } = state.teach.lessons.iterations;
    setText(readout, shown ? `Level ${level} of ${last}: ${level === 0 ? 'the control polygon' : `${polygonCount(state, level)} points`}; the limit curve is drawn in full.` : '');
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
      const { iterations } = state.teach.lessons;
      if (!inputs.changed([iterations, state.design])) return;
      const { shown, level, last, playing } = iterations;
      setFlag(show, 'checked', shown);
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

  function polygonCount(state: AppState, level: number): string {
    const polygon = answeredFor === state.design ? polygons[level - 1] : undefined;
    return polygon === undefined ? '…' : String(polygon.length / 2);
  }
}
