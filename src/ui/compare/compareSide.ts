import { foldCard } from '../fold';
import { sideCaptions } from '../../state/compare/figures';
import { createCompareSide as createSideState } from '../../state/compare/side';
import { figureById } from '../../state/figures';
import type { Store } from '../../state/store';
import type { AppState, Scheme } from '../../state/types';
import { isTeachAction } from '../../state/teach/index';
import type { WorkerLike } from '../../worker/client';
import type { JobClient } from '../../worker/jobClient';
import type { FrameResult } from '../../worker/protocol';
import { createMaskChart } from '../charts/maskChart';
import { createPhiChart } from '../charts/phiChart';
import { createParamSliders } from '../controls/paramSliders';
import { createSchemeSelect } from '../controls/schemeSelect';
import { block, groupHeading, textButton } from '../dom';
import { setAttr, setFlag, setText } from '../draw/domWrites';
import { createEditor, type EditorView } from '../editor/editor';
import { schemeName, schemeParamsText } from '../format/scheme';
import { setScriptedText } from '../format/scripts';
import type { Layout } from '../layout';
import { keepDrawingWhenPrinted } from '../modes/print';
import { createFramePredictor } from '../predictedFrame';
import { createProperties } from '../properties';
import type { Dispatch, View } from '../view';
import type { TeachContext } from '../teach/context';
import { createEditorLegend } from '../teach/editorLegend';
import { createIterationLayer } from '../teach/iterationLayer';
import { createLazyNonVisual } from '../nonvisual/lazyNonVisual';
import { createOverlayLayer } from '../teach/overlayLayer';
import { createPanelOperator } from '../teach/panelOperator';
import { createCompareFrames } from './compareFrames';
// The English of this chunk's views arrives with them.
import '../../i18n/late';
import { sideCaptionText } from '../format/figureText';
import { t } from '../../i18n/catalog';

/** What each side is called, on the page and in accessible names: the papers' left and right panels. */
export const SIDE_WORDS = {
  primary: (): string => t('modes.left'),
  compare: (): string => t('modes.right'),
  suffix: (): string => t('compare.suffix'),
};

export interface CompareSideView extends View {
  /** Frames the control points in the second editor too (the Fit view button). */
  fit(): void;
  /** Test hook: makes the second editor's worker crash. */
  crash(): void;
}

export interface CompareSideOptions {
  readonly store: Store;
  readonly dispatch: Dispatch;
  readonly spawn: () => WorkerLike;
  /** The teaching worker, which computes the right editor's overlays, iterations and S f on channels of their own. */
  readonly jobs: JobClient;
}

/** "Left · Pitolli: h = 0.5, N = 2, M = 3": which side, and its scheme with the values now set. */
export function sideLabel(side: string, scheme: Scheme): string {
  return `${side} · ${schemeName(scheme)}: ${schemeParamsText(scheme)}`;
}

/** Gives a view's own SVG the name of its right-hand twin, so that the two are told apart by name. */
function rename(container: HTMLElement, name: string): void {
  container.querySelector('svg')?.setAttribute('aria-label', name);
}

/**
 * Side by side (design.compare): a second editor on the same polygon, with its own scheme selector and sliders,
 * φ, mask and properties, drawn in the same animation frame as the first editor from a state of its own
 * (state/compare/side.ts). Its scheme actions carry side: 'compare'; a drag in it moves the shared polygon.
 */
export function createCompareSideView(layout: Layout, options: CompareSideOptions): CompareSideView {
  const { store, dispatch } = options;
  const doc = layout.app.ownerDocument;
  const sideOf = createSideState();
  const current = (): AppState => sideOf(store.getState()) ?? store.getState();
  const onSide: Dispatch = (action, event) => {
    const routed = action.type === 'design/setScheme' || action.type === 'design/chooseScheme' || action.type === 'design/setParam' ? { ...action, side: 'compare' as const } : action;
    dispatch(routed, event);
  };

  const primaryLabel = doc.createElement('p');
  primaryLabel.className = 'editor-label';
  primaryLabel.hidden = true;
  // Right above the drawing, under the designer's bar, however late side by side is first opened.
  layout.editor.insertBefore(primaryLabel, layout.editor.querySelector(':scope > svg'));

  const root = layout.compare;
  const home = root.parentElement!;
  const stage = block(root, 'stage second-stage');
  const editorRegion = doc.createElement('section');
  editorRegion.className = 'editor second-editor';
  editorRegion.setAttribute('aria-label', `${t('layout.editor')}${SIDE_WORDS.suffix()}`);
  stage.append(editorRegion);
  const label = block(editorRegion, 'editor-label', 'p');
  // A left/right figure's panels each say what they show, right under their drawing, as in the paper.
  const leftCaption = doc.createElement('p');
  leftCaption.className = 'side-caption';
  leftCaption.hidden = true;
  layout.editor.after(leftCaption);
  const rightCaption = block(stage, 'side-caption', 'p');
  rightCaption.hidden = true;
  let shownCaptions: { readonly left: string; readonly right: string } | null = null;
  const editor: EditorView = createEditor(editorRegion, dispatch, { onViewChange: () => frames.ask(), getState: current });
  rename(editorRegion, `${t('editor.name')}${SIDE_WORDS.suffix()}`);
  keepDrawingWhenPrinted(editorRegion);

  const controls = doc.createElement('section');
  controls.className = 'panel controls second-controls';
  controls.setAttribute('aria-label', `${t('layout.controls')}${SIDE_WORDS.suffix()}`);
  root.append(controls);
  const group = block(controls, 'control-group');
  group.dataset.group = 'subdivision';
  groupHeading(group, t('compare.rightEditor'));

  const details = doc.createElement('aside');
  details.className = 'side second-details';
  details.setAttribute('aria-label', `${t('layout.details')}${SIDE_WORDS.suffix()}`);
  root.append(details);
  const chart = (className: string): HTMLElement => block(details, `panel chart ${className}`, 'section');
  const phi = chart('phi-chart');
  const mask = chart('mask-chart');
  const properties = block(details, 'panel properties', 'section');
  properties.setAttribute('aria-label', `${t('layout.properties')}${SIDE_WORDS.suffix()}`);
  foldCard(properties, t('layout.properties'), { headingClass: 'properties-title', closedWhenNarrow: true });

  // The right panel's own teaching views, drawn from its own teaching state (state.compare.teach).
  const teach: TeachContext = {
    dispatch: (action, event) => dispatch(isTeachAction(action) ? { type: 'compare/teach', action } : action, event),
    jobs: options.jobs,
    editor,
    getState: current,
  };
  const views: View[] = [
    editor,
    createOverlayLayer(teach, 'right-overlays', 'right-overlays'),
    createIterationLayer(teach, 'right-iterations'),
    createEditorLegend(editorRegion),
    createPanelOperator(editorRegion, teach, { name: () => `${t('teach.functionModeChart.operatorSF')}${SIDE_WORDS.suffix()}`, channel: 'right-operator', panel: 'right' }),
    createSchemeSelect(group, onSide, { name: `${t('controls.scheme')}${SIDE_WORDS.suffix()}` }),
    createParamSliders(group, onSide, { nameSuffix: SIDE_WORDS.suffix() }),
    createPhiChart(phi),
    createMaskChart(mask),
    createProperties(properties, { nameSuffix: SIDE_WORDS.suffix() }),
    createLazyNonVisual({ editor: editorRegion, stage, phi, mask }, editor, (text) => dispatch({ type: 'notices/notify', kind: 'error', text })),
  ];
  rename(phi, `${t('charts.phi.name')}${SIDE_WORDS.suffix()}`);
  rename(mask, `${t('charts.mask.name')}${SIDE_WORDS.suffix()}`);
  const closeRow = block(controls, 'second-close-row');
  const close = textButton(closeRow, t('compare.close'), 'second-close', (event) => dispatch({ type: 'design/setCompare', scheme: null }, event));
  close.title = t('compare.close.title');

  const predictor = createFramePredictor();
  const frames = createCompareFrames({ store, spawn: options.spawn, side: sideOf, view: () => ({ pixelsPerUnit: editor.pixelsPerUnit() }), predictor });
  // The worker's frame drawn last: its buffers go back to the worker once a newer one is drawn.
  let drawnFrame: FrameResult | null = null;

  return {
    render(state) {
      const side = sideOf(state);
      setAttr(layout.app, 'data-compare', side === null ? null : '');
      setFlag(root, 'hidden', side === null);
      // With one editor the page holds one: the second stands in the document only while side by side is on.
      if (side === null) root.remove();
      else if (!root.isConnected) home.append(root);
      setFlag(primaryLabel, 'hidden', side === null);
      const { figure, part } = state.teach.lessons;
      const captions = sideCaptions(figure === null ? null : figureById(figure), part, state.design);
      setFlag(leftCaption, 'hidden', captions === null);
      setFlag(rightCaption, 'hidden', captions === null);
      if (captions !== null && shownCaptions !== captions) {
        setScriptedText(leftCaption, sideCaptionText(figure ?? '', 'left', captions.left));
        setScriptedText(rightCaption, sideCaptionText(figure ?? '', 'right', captions.right));
      }
      shownCaptions = captions;
      if (side === null) return;
      for (const [node, text] of [[primaryLabel, sideLabel(SIDE_WORDS.primary(), state.design.scheme)], [label, sideLabel(SIDE_WORDS.compare(), side.design.scheme)]] as const) {
        setText(node, text);
        setAttr(node, 'title', text);
      }
      // A zoom of the second editor changes its auto level; asking again is free when nothing changed.
      frames.ask();
      const frame = side.frame.result;
      const predicted = predictor.predict(frame, side);
      for (const view of views) view.render(side, predicted?.frame ?? frame);
      if (drawnFrame && drawnFrame !== frame) frames.recycle(drawnFrame);
      drawnFrame = frame;
    },
    fit: () => editor.fit(),
    crash: () => frames.crash(),
  };
}
