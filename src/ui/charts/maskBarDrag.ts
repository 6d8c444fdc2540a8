import { isCustom, type CustomScheme } from '../../schemes/index';
import { pointer } from 'd3-selection';
import { dragCoefficient, isSymmetricList } from '../../state/custom/drag';
import type { AppState } from '../../state/types';
import { labelledCheckbox } from '../dom';
import { coefficientLabel } from '../format/coefficient';
import type { Dispatch } from '../view';
import { setAttr, setFlag } from '../draw/domWrites';
import { claimTouch } from '../touchClaim';
import { t } from '../../i18n/catalog';

type Custom = CustomScheme;

/** Values a dragged bar snaps to: multiples of 1/128, which hold 9/16, 3/8 and the like exactly. */
const SNAP = 128;
/** Pointer travel, in chart units, before a press becomes a drag. */
const SLOP = 3;

type DragState =
  | { readonly kind: 'idle' }
  | { readonly kind: 'pointing'; readonly index: number; readonly y: number; readonly start: Custom; readonly pointerId: number }
  | { readonly kind: 'dragging'; readonly index: number; readonly start: Custom; readonly pointerId: number };

/** The chart's y scale: pixel to value, and the values its axis spans. */
interface ValueScale {
  invert(pixel: number): number;
  domain(): number[];
}

/** The mask chart's part in editing a custom mask: its current y scale and bars, given at each render. */
export interface BarDrag {
  /** Whether a bar is being dragged: the chart then keeps its value range from growing and shrinking under the pointer. */
  readonly active: () => boolean;
  update(state: AppState, y: ValueScale, bars: readonly SVGGElement[]): void;
}

/**
 * Dragging the bars of a custom mask (idle → pointing → dragging): a press that moves more than SLOP units
 * starts one undoable gesture, each move sets a_k (snapped to 1/128) while the other coefficients of its
 * phase keep the sum rule (dragCoefficient), and release commits it; Escape puts the mask back. A focused bar
 * moves by 1/64 with the arrow keys (1/8 with Shift).
 */
export function createBarDrag(container: HTMLElement, group: SVGGElement, dispatch: Dispatch): BarDrag {
  const symmetricBox = labelledCheckbox(container, t('charts.mask.symmetric'));
  const symmetricField = symmetricBox.parentElement!;
  symmetricField.classList.add('mask-drag-option');
  symmetricField.hidden = true;
  symmetricBox.checked = true;
  let state: DragState = { kind: 'idle' };
  let scheme: Custom | null = null;
  let scale: ValueScale | null = null;
  let wasSymmetric = true;
  const chart = group.ownerSVGElement;

  const indexOf = (target: EventTarget | null): number | null => {
    const bar = (target as Element | null)?.closest?.('g.mask-coefficient');
    const index = bar?.getAttribute('data-index');
    return index === null || index === undefined ? null : Number(index);
  };
  const move = (start: Custom, index: number, value: number, event: Event): void => {
    const a = dragCoefficient(start.a, start.M, { index, value: Math.round(value * SNAP) / SNAP, symmetric: symmetricBox.checked });
    if (a !== null) dispatch({ type: 'design/setScheme', scheme: { ...start, a } }, event);
  };

  claimTouch(group, (target) => scheme !== null && indexOf(target) !== null);
  group.addEventListener('pointerdown', (event) => {
    const index = indexOf(event.target);
    if (scheme === null || index === null || event.button !== 0) return;
    state = { kind: 'pointing', index, y: pointer(event, group)[1], start: scheme, pointerId: event.pointerId };
    group.setPointerCapture?.(event.pointerId);
    event.preventDefault();
  });
  group.addEventListener('pointermove', (event) => {
    if (state.kind === 'idle' || event.pointerId !== state.pointerId || scale === null) return;
    const [, y] = pointer(event, group);
    if (state.kind === 'pointing') {
      if (Math.abs(y - state.y) < SLOP) return;
      dispatch({ type: 'history/gestureBegin' }, event);
      state = { kind: 'dragging', index: state.index, start: state.start, pointerId: state.pointerId };
    }
    move(state.start, state.index, scale.invert(y), event);
  });
  const end = (event: PointerEvent) => {
    if (state.kind === 'dragging' && event.pointerId === state.pointerId) dispatch({ type: event.type === 'pointercancel' ? 'history/gestureCancel' : 'history/gestureCommit' }, event);
    if (state.kind !== 'idle' && event.pointerId === state.pointerId) state = { kind: 'idle' };
  };
  group.addEventListener('pointerup', end);
  group.addEventListener('pointercancel', end);
  group.addEventListener('keydown', (event) => {
    if (event.key === 'Escape' && state.kind === 'dragging') {
      dispatch({ type: 'history/gestureCancel' }, event);
      state = { kind: 'idle' };
      return;
    }
    const index = indexOf(event.target);
    const steps: Record<string, number> = { ArrowUp: 1, ArrowRight: 1, ArrowDown: -1, ArrowLeft: -1, PageUp: 8, PageDown: -8 };
    if (scheme === null || index === null || state.kind !== 'idle' || !(event.key in steps)) return;
    event.preventDefault();
    move(scheme, index, scheme.a[index]! + ((event.shiftKey ? 8 : 1) * steps[event.key]!) / 64, event);
  });

  return {
    active: () => state.kind === 'dragging',
    update(app, y, bars) {
      const next = app.design.scheme;
      scheme = isCustom(next) ? next : null;
      scale = y;
      setFlag(symmetricField, 'hidden', scheme === null);
      // A new mask starts out kept symmetric when it is symmetric.
      if (scheme !== null && state.kind === 'idle') {
        const symmetric = isSymmetricList(scheme.a);
        if (symmetric !== wasSymmetric) symmetricBox.checked = symmetric;
        wasSymmetric = symmetric;
      }
      // Sliders cannot sit in an image (its children are presentational): the chart is a group while they are there.
      if (chart) setAttr(chart, 'role', scheme === null ? 'img' : 'group');
      const [low, high] = y.domain();
      for (const bar of bars) {
        const index = Number(bar.getAttribute('data-index'));
        if (scheme === null) {
          for (const name of ['tabindex', 'role', 'aria-label', 'aria-valuenow', 'aria-valuetext', 'aria-valuemin', 'aria-valuemax']) bar.removeAttribute(name);
          // classList.remove writes the class attribute even when the token is absent: a style recalc each frame.
          if (bar.classList.contains('draggable')) bar.classList.remove('draggable');
          continue;
        }
        if (!bar.classList.contains('draggable')) bar.classList.add('draggable');
        setAttr(bar, 'tabindex', '0');
        setAttr(bar, 'role', 'slider');
        setAttr(bar, 'aria-label', `a${index}`);
        setAttr(bar, 'aria-valuenow', String(scheme.a[index] ?? 0));
        // The range the chart's axis shows now; it grows to hold any value a key or a drag gives.
        setAttr(bar, 'aria-valuemin', String(low));
        setAttr(bar, 'aria-valuemax', String(high));
        setAttr(bar, 'aria-valuetext', coefficientLabel(scheme.a[index] ?? 0));
      }
    },
  };
}
