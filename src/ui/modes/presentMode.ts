import { shownViews } from '../../state/view/show';
import type { AppState } from '../../state/types';
import { setAttr, setFlag } from '../draw/domWrites';
import { textButton } from '../dom';
import type { Dispatch } from '../view';
import type { Fullscreen } from './fullscreen';
import { presentGrid } from './presentGrid';
import { createPresentShow } from './presentShow';
import { createPresentSlides } from './presentSlides';
import { t } from '../../i18n/catalog';

export interface PresentMode {
  /** The presentation bar (Leave presentation, Fullscreen), for other views' buttons in this mode. */
  readonly bar: HTMLElement;
  /** Enters presentation mode, fullscreen where allowed (call from a click, so that the browser permits it). */
  enter(event?: Event): void;
  render(state: AppState): void;
}

/**
 * Presentation mode: the chosen views fill the screen (the curve, the mask, φ, S f), beside them the figure's
 * caption and legend and the sliders (present.css, presentGrid.ts). A bar above them steps through the figures,
 * chooses the views, leaves the mode or toggles fullscreen; Escape leaves, and so does leaving fullscreen that the
 * mode itself asked for (the browser takes that Escape).
 */
export function createPresentMode(app: HTMLElement, stage: HTMLElement, dispatch: Dispatch, getState: () => AppState, fullscreen: Fullscreen): PresentMode {
  const doc = stage.ownerDocument;
  const bar = doc.createElement('div');
  bar.className = 'present-bar';
  bar.setAttribute('role', 'group');
  bar.setAttribute('aria-label', t('modes.presentation'));
  bar.hidden = true;
  stage.prepend(bar);
  const leave = (event?: Event): void => {
    fullscreenByMode = false;
    fullscreen.exit();
    dispatch({ type: 'view/set', view: { present: false } }, event);
  };
  const leaveButton = textButton(bar, t('modes.leave'), 'present-leave', (event) => leave(event));
  leaveButton.title = t('modes.leave.title');
  const fullscreenButton = textButton(bar, t('modes.fullscreen'), 'present-fullscreen', () => {
    if (fullscreen.isOn()) {
      fullscreenByMode = false;
      fullscreen.exit();
    } else {
      fullscreenByMode = true;
      fullscreen.enter();
    }
  });
  fullscreenButton.hidden = !fullscreen.available;
  const slides = createPresentSlides(bar, dispatch, getState);
  const show = createPresentShow(bar, dispatch);

  // Whether the fullscreen now on was asked for by this mode: then leaving it leaves the mode too.
  let fullscreenByMode = false;
  fullscreen.onChange(() => {
    const on = fullscreen.isOn();
    setAttr(fullscreenButton, 'aria-pressed', String(on));
    if (!on && fullscreenByMode && getState().view.present) leave();
    if (!on) fullscreenByMode = false;
  });

  // After the editor's own Escape (a drag put back) and any dialog's: those mark the event handled.
  doc.defaultView?.addEventListener('keydown', (event) => {
    if (event.key !== 'Escape' || event.defaultPrevented || !getState().view.present) return;
    if (doc.querySelector('dialog[open]') !== null) return;
    event.preventDefault();
    leave(event);
  });

  let grid = '';
  return {
    bar,
    enter(event) {
      dispatch({ type: 'view/set', view: { present: true } }, event);
      fullscreenByMode = fullscreen.available;
      fullscreen.enter();
    },
    render(state) {
      setFlag(bar, 'hidden', !state.view.present);
      setAttr(fullscreenButton, 'aria-pressed', String(fullscreen.isOn()));
      const views = shownViews(state);
      setAttr(app, 'data-show', views.join(' '));
      if (!state.view.present) {
        if (grid !== '') for (const property of ['grid-template-columns', 'grid-template-rows', 'grid-template-areas']) app.style.removeProperty(property);
        grid = '';
        return;
      }
      slides.render(state);
      show.render(state);
      const { columns, rows, areas } = presentGrid(views, state.design.compare !== undefined, state.teach.lessons.figure !== null, state.course.lesson !== null);
      if (grid === areas + columns) return;
      grid = areas + columns;
      // The CSSOM, not a style attribute: the page's CSP allows no inline styles.
      app.style.setProperty('grid-template-columns', columns);
      app.style.setProperty('grid-template-rows', rows);
      app.style.setProperty('grid-template-areas', areas);
    },
  };
}
