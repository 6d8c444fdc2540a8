import { setFlag } from '../draw/domWrites';
import type { Dispatch, View } from '../view';
import { labelledCheckbox, labelledSelect, setValue } from '../dom';
import { endsFromOption, endsOptions, LEVEL_OPTIONS, levelFromOption, optionForLevel } from './options';
import { t } from '../../i18n/catalog';

/** The curve's controls: Level (auto or 0 … 10), Closed, and Ends (only for an open polygon). */
export function createCurveOptions(parent: HTMLElement, dispatch: Dispatch): View {
  const level = labelledSelect(
    parent,
    t('controls.level'),
    LEVEL_OPTIONS.map((value) => ({ value, label: value === 'auto' ? t('controls.auto') : value })),
  );
  const closed = labelledCheckbox(parent, t('controls.closed'));
  const ends = labelledSelect(parent, t('controls.ends'), endsOptions());

  level.addEventListener('change', (event) => {
    const chosen = levelFromOption(level.value);
    if (chosen !== null) dispatch({ type: 'design/setLevel', level: chosen }, event);
  });
  closed.addEventListener('change', (event) => dispatch({ type: 'design/setClosed', closed: closed.checked }, event));
  ends.addEventListener('change', (event) => {
    const chosen = endsFromOption(ends.value);
    if (chosen !== null) dispatch({ type: 'design/setEnds', ends: chosen }, event);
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
  const levels = labelledCheckbox(parent, t('controls.showLevels'));
  const readout = labelledCheckbox(parent, t('controls.showSpeed'));
  const fit = parent.ownerDocument.createElement('button');
  fit.type = 'button';
  fit.className = 'fit-view';
  fit.textContent = t('controls.fitView');
  parent.append(fit);

  levels.addEventListener('change', (event) => dispatch({ type: 'view/setShowLevels', show: levels.checked }, event));
  readout.addEventListener('change', (event) => dispatch({ type: 'view/setShowReadout', show: readout.checked }, event));
  fit.addEventListener('click', () => onFit());

  return {
    render(state) {
      setFlag(levels, 'checked', state.showLevels);
      setFlag(readout, 'checked', state.showReadout);
    },
  };
}
