import { normalShow, SHOW_VIEWS, shownViews, type ShowView } from '../../state/view/show';
import type { AppState } from '../../state/types';
import { uniqueId } from '../dom';
import type { Dispatch } from '../view';
import { t } from '../../i18n/catalog';

/**
 * The Show choice of presentation mode: which views are projected (the curve, the mask, φ, S f). Its default is
 * what the open figure is about; a choice goes into the link as show=…. At least one view stays chosen.
 */
export function createPresentShow(parent: HTMLElement, dispatch: Dispatch): { render(state: AppState): void } {
  const doc = parent.ownerDocument;
  const group = doc.createElement('fieldset');
  group.className = 'present-show';
  const legend = doc.createElement('legend');
  legend.textContent = t('modes.show');
  group.append(legend);
  parent.append(group);
  const boxes = new Map<ShowView, HTMLInputElement>();
  for (const view of SHOW_VIEWS) {
    const label = doc.createElement('label');
    label.className = 'present-show-choice';
    const box = doc.createElement('input');
    box.type = 'checkbox';
    box.id = uniqueId(`show-${view}`);
    box.value = view;
    label.append(box, doc.createTextNode(t(`modes.show.${view}`)));
    group.append(label);
    boxes.set(view, box);
  }
  group.addEventListener('change', (event) => {
    const chosen = normalShow(SHOW_VIEWS.filter((view) => boxes.get(view)!.checked));
    const target = event.target as HTMLInputElement;
    // The last view cannot be taken away: something is always projected.
    if (chosen === null) {
      target.checked = true;
      return;
    }
    dispatch({ type: 'view/set', view: { show: chosen } }, event);
    // S f is function mode's chart: choosing it turns function mode on.
    if (target.value === 'sf' && target.checked) dispatch({ type: 'analysis/setFunctionMode', on: true }, event);
  });
  return {
    render(state) {
      const shown = shownViews(state);
      for (const [view, box] of boxes) {
        const on = shown.includes(view);
        if (box.checked !== on) box.checked = on;
      }
    },
  };
}
