import { POINT_CAUSE } from '../../state/controlCause';
import { parseNumberText } from '../../state/numberText';
import type { AppState, Point } from '../../state/types';
import { setFlag, setText } from '../draw/domWrites';
import { labelFor, uniqueId } from '../dom';
import { historyKey } from '../shortcuts';
import type { Dispatch, View } from '../view';
import { t } from '../../i18n/catalog';

/** A number box and its visible label, side by side. */
function numberBox(parent: HTMLElement, label: string): HTMLInputElement {
  const doc = parent.ownerDocument;
  const field = doc.createElement('span');
  field.className = 'coordinate';
  const input = doc.createElement('input');
  input.type = 'number';
  input.step = 'any';
  input.id = uniqueId(`coordinate-${label}`);
  input.autocomplete = 'off';
  const text = labelFor(input, label);
  field.append(text, input);
  parent.append(field);
  return input;
}

/**
 * The selected point's coordinates as number boxes "x" and "y". Typing changes nothing until Enter (or leaving
 * both boxes) commits them as one move, one undo step; Escape puts back the point's own values.
 */
export function createCoordinateFields(parent: HTMLElement, dispatch: Dispatch, getState: () => AppState): View {
  const doc = parent.ownerDocument;
  const group = doc.createElement('div');
  group.className = 'coordinates';
  group.setAttribute('role', 'group');
  group.setAttribute('aria-label', t('editor.selected'));
  const name = doc.createElement('span');
  name.className = 'coordinates-name';
  group.append(name);
  parent.append(group);
  const boxes = [numberBox(group, 'x'), numberBox(group, 'y')] as const;
  // Boxes the user has typed into since the last commit: a render leaves them alone.
  const edited = new Set<HTMLInputElement>();

  const selectedPoint = (state: AppState): Point | null => (state.selected === null ? null : state.design.points[state.selected] ?? null);

  const restore = (): void => {
    edited.clear();
    show(getState());
  };

  const commit = (event: Event): void => {
    const state = getState();
    const point = selectedPoint(state);
    if (point === null || edited.size === 0) return;
    const values = boxes.map((box, axis) => (edited.has(box) ? parseNumberText(box.value) : point[axis]));
    const bad = values.findIndex((value) => value === undefined);
    if (bad >= 0) {
      dispatch({ type: 'notices/notify', kind: 'error', text: t('editor.notANumber', { axis: bad === 0 ? 'x' : 'y' }), cause: POINT_CAUSE }, event);
      restore();
      return;
    }
    edited.clear();
    dispatch({ type: 'design/movePoint', index: state.selected!, point: [values[0]!, values[1]!] }, event);
    show(getState());
  };

  for (const box of boxes) {
    box.addEventListener('input', () => edited.add(box));
    box.addEventListener('keydown', (event) => {
      if (event.key === 'Enter') {
        event.preventDefault();
        commit(event);
      } else if (event.key === 'Escape' && edited.size > 0) {
        event.preventDefault();
        event.stopPropagation();
        restore();
      } else if (edited.size === 0 && historyKey(event) !== null) {
        // Nothing typed since the last commit: Ctrl+Z undoes that commit, as it would outside the box.
        event.preventDefault();
        dispatch({ type: historyKey(event)! }, event);
      }
    });
  }
  // Leaving the boxes keeps what was typed, as a text field would; moving from x to y does not commit yet.
  group.addEventListener('focusout', (event) => {
    if (!(event.relatedTarget instanceof Node && group.contains(event.relatedTarget))) commit(event);
  });

  function show(state: AppState): void {
    const point = selectedPoint(state);
    setText(name, point === null ? t('editor.noPoint') : t('editor.point', { n: String(state.selected! + 1) }));
    boxes.forEach((box, axis) => {
      setFlag(box, 'disabled', point === null);
      if (edited.has(box)) return;
      const value = point === null ? '' : String(point[axis]! + 0);
      if (box.value !== value) box.value = value;
    });
  }

  let shownSelection: number | null = null;
  return {
    render(state) {
      // A new selection drops what was typed for the old one.
      if (state.selected !== shownSelection) edited.clear();
      shownSelection = state.selected;
      show(state);
    },
  };
}
