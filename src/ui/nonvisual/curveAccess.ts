import { t } from '../../i18n/catalog';
import type { CurveFacts } from '../../state/nonvisual/curveFacts';
import type { CurveSamples } from '../../state/nonvisual/curveSamples';
import { markerStep } from '../../state/nonvisual/marker';
import { setAttr, setText } from '../draw/domWrites';
import type { EditorView } from '../editor/editor';
import { toScreen } from '../editor/viewTransform';
import { markerText } from './describe';

export interface CurveAccess {
  /**
   * The curve now drawn, with its facts (null: none), as a function: they walk the whole curve, and are only
   * asked for when the marker is on it or a key moves it. The marker keeps its sample when it can.
   */
  update(curveNow: () => { readonly samples: CurveSamples | null; readonly facts: CurveFacts | null }): void;
}

const SVG = 'http://www.w3.org/2000/svg';

/**
 * The limit curve as a keyboard stop: ← and → move a marker along t (Shift a whole span), Home and End go to the
 * ends, and the readout "t, γ(t), κ(t)" is said politely. The marker is view state, like the pan and zoom.
 */
export function createCurveAccess(editor: EditorView, curve: SVGElement, readout: HTMLElement): CurveAccess {
  const layer = editor.screenLayer('curve-marker');
  layer.setAttribute('class', 'curve-marker');
  const ring = layer.ownerDocument.createElementNS(SVG, 'circle');
  ring.setAttribute('r', '7');
  ring.setAttribute('visibility', 'hidden');
  layer.append(ring);
  const hint = layer.ownerDocument.createElementNS(SVG, 'desc');
  curve.prepend(hint);
  let samples: CurveSamples | null = null;
  let facts: CurveFacts | null = null;
  let index: number | null = null;
  let pending: (() => { readonly samples: CurveSamples | null; readonly facts: CurveFacts | null }) | null = null;
  const take = (): void => {
    if (pending === null) return;
    ({ samples, facts } = pending());
    pending = null;
    if (samples === null || index === null || index >= samples.count) index = null;
  };

  const place = (): void => {
    const shown = samples !== null && index !== null && index < samples.count && curve.ownerDocument.activeElement === curve;
    setAttr(ring, 'visibility', shown ? null : 'hidden');
    if (!shown) return;
    const [x, y] = toScreen(editor.transform(), [samples!.points[2 * index!]!, samples!.points[2 * index! + 1]!]);
    setAttr(ring, 'cx', String(x));
    setAttr(ring, 'cy', String(y));
  };
  editor.onTransform(place);

  curve.setAttribute('tabindex', '0');
  curve.setAttribute('focusable', 'true');
  setText(hint, t('nonvisual.curve.name'));
  curve.addEventListener('focus', place);
  curve.addEventListener('blur', place);
  curve.addEventListener('keydown', (event) => {
    take();
    if (samples === null || facts === null || event.ctrlKey || event.metaKey || event.altKey) return;
    const next = markerStep(samples, index, event);
    if (next === null) return;
    // The editor's own keys would move the selected point.
    event.preventDefault();
    event.stopPropagation();
    index = next;
    setText(readout, markerText(samples, facts, index));
    place();
  });

  return {
    update(curveNow) {
      pending = curveNow;
      // A marker on the curve follows it now; otherwise the curve is walked at the next key.
      if (index !== null) take();
      place();
    },
  };
}
