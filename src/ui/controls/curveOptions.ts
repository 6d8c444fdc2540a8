import { setFlag } from '../draw/domWrites';
import type { Dispatch, View } from '../view';
import { labelledCheckbox, labelledSelect, setValue } from '../dom';
import { endsFromOption, ENDS_OPTIONS, LEVEL_OPTIONS, levelFromOption, optionForLevel } from './options';

/** The curve's controls: Level (auto or 0 … 10), Closed, and Ends (only for an open polygon). */
export function createCurveOptions(parent: HTMLElement, dispatch: Dispatch): View {
  const level = labelledSelect(
    parent,
    'Level',
    LEVEL_OPTIONS.map((value) => ({ value, label: value === 'auto' ? 'auto' : value })),
  );
  const closed = labelledCheckbox(parent, 'Closed');
  const ends = labelledSelect(parent, 'Ends', ENDS_OPTIONS);

  level.addEventListener('change', (event) => {
    const chosen = levelFromOption(level.value);
    if (chosen !== null) dispatch({ type: 'setLevel', level: chosen }, event);
  });
  closed.addEventListener('change', (event) => dispatch({ type: 'setClosed', closed: closed.checked }, event));
  ends.addEventListener('change', (event) => {
    const chosen = endsFromOption(ends.value);
    if (chosen !== null) dispatch({ type: 'setEnds', ends: chosen }, event);
  });

  return {
    render(state) {
      const { design } = state;
      setValue(level, optionForLevel(design.level));
      setFlag(closed, 'checked', design.closed);
      setValue(ends, design.ends);
      // A closed polygon has no ends.
      setFlag(ends, 'disabled', design.closed);
    },
  };
}

/** The display controls: Show level polygons, Fit view and Show speed. */
export function createDisplayOptions(parent: HTMLElement, dispatch: Dispatch, onFit: () => void): View {
  const levels = labelledCheckbox(parent, 'Show level polygons');
  const readout = labelledCheckbox(parent, 'Show speed');
  const fit = parent.ownerDocument.createElement('button');
  fit.type = 'button';
  fit.className = 'fit-view';
  fit.textContent = 'Fit view';
  parent.append(fit);

  levels.addEventListener('change', (event) => dispatch({ type: 'setShowLevels', show: levels.checked }, event));
  readout.addEventListener('change', (event) => dispatch({ type: 'setShowReadout', show: readout.checked }, event));
  fit.addEventListener('click', () => onFit());

  return {
    render(state) {
      setFlag(levels, 'checked', state.showLevels);
      setFlag(readout, 'checked', state.showReadout);
    },
  };
}
