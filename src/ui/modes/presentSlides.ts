import { FIGURES, figureLabel } from '../../state/figures';
import type { AppState } from '../../state/types';
import { textButton } from '../dom';
import { setAttr, setText } from '../draw/domWrites';
import type { Dispatch } from '../view';
import { t } from '../../i18n/catalog';

/** The figure `step` slides from the open one (the gallery's order, round the end); with none open, the first or last. */
export function slideAfter(figure: string | null, step: 1 | -1): string {
  const index = FIGURES.findIndex((f) => f.id === figure);
  if (index < 0) return FIGURES[step === 1 ? 0 : FIGURES.length - 1]!.id;
  return FIGURES[(index + step + FIGURES.length) % FIGURES.length]!.id;
}

/** Keys that belong to what has focus: a field, a slider, a select, a control point or the mask's bars. */
function keyOwnedByFocus(target: EventTarget | null): boolean {
  if (!(target instanceof Element)) return false;
  return target.closest('input, select, textarea, [role="slider"], [contenteditable], svg') !== null;
}

/**
 * The papers' figures as slides: Previous and Next buttons in the presentation bar, and ← and → anywhere the key
 * does not already move something. Each step opens the figure (one undo step) and shows what it is about.
 */
export function createPresentSlides(parent: HTMLElement, dispatch: Dispatch, getState: () => AppState): { render(state: AppState): void } {
  const doc = parent.ownerDocument;
  const group = doc.createElement('div');
  group.className = 'present-slides';
  group.setAttribute('role', 'group');
  group.setAttribute('aria-label', t('modes.figures'));
  parent.append(group);
  const go = (step: 1 | -1, event: Event): void => {
    dispatch({ type: 'figures/open', figure: slideAfter(getState().teach.lessons.figure, step) }, event);
    dispatch({ type: 'view/set', view: { show: null } }, event);
  };
  const previous = textButton(group, t('modes.previous'), 'present-previous', (event) => go(-1, event));
  previous.title = t('modes.previous.title');
  const position = doc.createElement('span');
  position.className = 'present-position';
  group.append(position);
  const next = textButton(group, t('modes.next'), 'present-next', (event) => go(1, event));
  next.title = t('modes.next.title');

  doc.defaultView?.addEventListener('keydown', (event) => {
    if (!getState().view.present || event.defaultPrevented || event.altKey || event.ctrlKey || event.metaKey || event.shiftKey) return;
    if (event.key !== 'ArrowLeft' && event.key !== 'ArrowRight') return;
    if (keyOwnedByFocus(event.target) || doc.querySelector('dialog[open]') !== null) return;
    event.preventDefault();
    const by = event.key === 'ArrowRight' ? 1 : -1;
    // A lesson playing takes the keys: they step through it, not through the figures.
    const { course } = getState();
    if (course.lesson !== null) dispatch({ type: 'course/goto', step: course.step + by }, event);
    else go(by, event);
  });

  return {
    render(state) {
      const { figure } = state.teach.lessons;
      const index = FIGURES.findIndex((f) => f.id === figure);
      setText(position, index < 0 ? t('modes.present.figures', { count: FIGURES.length }) : t('modes.present.position', { figure: figureLabel(figure!), n: index + 1, count: FIGURES.length }));
      setAttr(position, 'aria-live', 'polite');
    },
  };
}
