import type { Dispatch, View } from '../view';
import { createCurveOptions, createDisplayOptions } from './curveOptions';
import { groupHeading } from '../dom';
import { createCustomMaskEditor } from './customMaskEditor';
import { createParamSliders } from './paramSliders';
import { createSchemeSelect } from './schemeSelect';
import { t } from '../../i18n/catalog';

export interface ControlsOptions {
  /** Called by the Fit view button: the editor frames the whole curve. */
  readonly onFit?: () => void;
}

/** The controls panel: scheme and parameters, the curve's options, and the display toggles. */
export function createControls(container: HTMLElement, dispatch: Dispatch, options: ControlsOptions = {}): View {
  const doc = container.ownerDocument;
  const group = (heading: string): HTMLElement => {
    const node = doc.createElement('div');
    node.className = 'control-group';
    node.dataset.group = heading.toLowerCase();
    container.append(node);
    groupHeading(node, heading);
    return node;
  };
  const subdivision = group(t('controls.subdivision'));
  const views: View[] = [
    createSchemeSelect(subdivision, dispatch),
    createParamSliders(subdivision, dispatch),
    createCustomMaskEditor(subdivision, dispatch),
    createCurveOptions(group(t('controls.curve')), dispatch),
    createDisplayOptions(group(t('controls.display')), dispatch, () => options.onFit?.()),
  ];
  return {
    render(state, frame) {
      for (const view of views) view.render(state, frame);
    },
  };
}
