import { limitExists } from '../../core/index';
import { t } from '../../i18n/catalog';
import { curveFacts, type CurveFacts } from '../../state/nonvisual/curveFacts';
import { curveSamples, parameterAt, type CurveSamples } from '../../state/nonvisual/curveSamples';
import { curveTrace, maskTrace, phiTrace, TRACE_SECONDS } from '../../state/nonvisual/sonify';
import type { AppState } from '../../state/types';
import type { FrameResult } from '../../worker/protocol';
import type { EditorView } from '../editor/editor';
import { keyViewTransform } from '../editor/keyView';
import { drawnUnjoined } from '../format/limitKind';
import { coefficientLabel } from '../format/coefficient';
import type { View } from '../view';
import { createChartBar } from './chartBar';
import { createCurveAccess } from './curveAccess';
import { curveTree, maskTree, phiTree } from './describe';
import { createListener, type Listener } from './listen';
import { createLiveDescription } from './liveDescription';
import type { TableData } from './dataTable';
import { localNumber } from '../format/localNumber';

export interface NonVisualRegions {
  /** The editor region: its svg holds the curve; the curve's bar goes in it, under the drawing. */
  readonly editor: HTMLElement;
  /** Where the curve's description and table open: the stage, under the editor. */
  readonly stage: HTMLElement;
  readonly phi: HTMLElement;
  readonly mask: HTMLElement;
}

const num = (value: number): string => localNumber(value, 4);

/**
 * The curve, φ and the mask by ear and in words: Listen (and L on a focused chart), Describe (a tree), Data table
 * (a real table), the curve's keyboard marker, keyboard pan and zoom of the drawing, and the live description.
 */
export function createNonVisual(regions: NonVisualRegions, editor: EditorView, listener: Listener = createListener(regions.editor.ownerDocument, () => null)): View {
  const doc = regions.editor.ownerDocument;
  const svg = regions.editor.querySelector<SVGSVGElement>('svg.editor-canvas')!;
  const curvePath = svg.querySelector<SVGPathElement>('path.curve')!;
  const phiSvg = regions.phi.querySelector<SVGSVGElement>('svg')!;
  const maskSvg = regions.mask.querySelector<SVGSVGElement>('svg')!;
  let state: AppState | null = null;
  let frame: FrameResult | null = null;
  let cache: { frame: FrameResult | null; samples: CurveSamples | null; facts: CurveFacts | null } = { frame: null, samples: null, facts: null };
  const curve = (): { samples: CurveSamples | null; facts: CurveFacts | null } => {
    if (cache.frame !== frame || state === null) {
      const samples = state === null ? null : curveSamples(state.design, frame);
      const continuous = frame !== null && limitExists(frame.info) && !drawnUnjoined(frame.info);
      cache = { frame, samples, facts: samples !== null && continuous ? curveFacts(samples) : null };
    }
    return cache;
  };

  const strip = doc.createElement('div');
  strip.className = 'editor-strip nonvisual-strip';
  regions.editor.append(strip);
  // Where the strip shares the legend's row (Embed, Present: nonvisual.css), the legend keeps clear of it.
  const Observer = doc.defaultView?.ResizeObserver;
  if (Observer !== undefined) new Observer(() => regions.editor.style.setProperty('--nonvisual-strip-width', `${Math.ceil(strip.offsetWidth)}px`)).observe(strip);
  const curvePanel = doc.createElement('div');
  curvePanel.className = 'nonvisual-panel';
  regions.editor.after(curvePanel);
  const readout = doc.createElement('p');
  readout.className = 'visually-hidden';
  readout.setAttribute('aria-live', 'polite');
  const live = doc.createElement('p');
  live.className = 'visually-hidden';
  live.setAttribute('aria-live', 'polite');
  curvePanel.append(readout, live);
  // One player for the page: its status and settings stand by the first editor's drawing.
  if (!listener.status.isConnected) curvePanel.append(listener.status);

  const curveBar = createChartBar({
    names: { group: 'nonvisual.bar.curve', listen: 'nonvisual.listen', describe: 'nonvisual.describe', table: 'nonvisual.table', tree: 'nonvisual.tree.curve' },
    bar: strip,
    panel: curvePanel,
    chart: curvePath,
    listen: () => listener.play((speed) => {
      const { samples, facts } = curve();
      return samples === null || facts === null ? null : curveTrace(samples, facts, TRACE_SECONDS / speed);
    }),
    tree: () => curveTree(curve().samples, curve().facts, frame?.info ?? null),
    table: (): TableData | null => {
      const { samples, facts } = curve();
      if (samples === null) return null;
      const p = samples.points;
      return {
        caption: t('nonvisual.table.curveCaption'),
        headers: [t('nonvisual.table.index'), 't', 'x', 'y', 'κ'],
        count: samples.count,
        row: (i) => [String(i), num(parameterAt(samples, i)), num(p[2 * i]!), num(p[2 * i + 1]!), facts === null || !Number.isFinite(facts.curvature[i]!) ? '—' : num(facts.curvature[i]!)],
      };
    },
  });
  if (!listener.settings.isConnected) strip.append(listener.settingsToggle, listener.settings);

  const phiPanel = doc.createElement('div');
  phiPanel.className = 'nonvisual-panel';
  const phiBar = createChartBar({
    names: { group: 'nonvisual.bar.phi', listen: 'nonvisual.listen.phi', describe: 'nonvisual.describe.phi', table: 'nonvisual.table.phi', tree: 'nonvisual.tree.phi' },
    bar: regions.phi,
    panel: phiPanel,
    chart: phiSvg,
    listen: () => listener.play((speed) => (frame === null ? null : phiTrace(frame.phi.x, frame.phi.y, TRACE_SECONDS / speed))),
    tree: () => phiTree(frame?.phi.x ?? null, frame?.phi.y ?? null, frame?.info ?? null),
    table: () => frame === null ? null : {
      caption: t('nonvisual.table.phiCaption'),
      headers: ['x', 'φ(x)'],
      count: Math.min(frame.phi.x.length, frame.phi.y.length),
      row: (i) => [num(frame!.phi.x[i]!), num(frame!.phi.y[i]!)],
    },
  });
  regions.phi.append(phiPanel);

  const maskPanel = doc.createElement('div');
  maskPanel.className = 'nonvisual-panel';
  const maskBar = createChartBar({
    names: { group: 'nonvisual.bar.mask', listen: 'nonvisual.listen.mask', describe: 'nonvisual.describe.mask', table: 'nonvisual.table.mask', tree: 'nonvisual.tree.mask' },
    bar: regions.mask,
    panel: maskPanel,
    chart: maskSvg,
    listen: () => listener.play((speed) => (frame === null || frame.mask.length === 0 ? null : maskTrace(frame.mask, speed))),
    tree: () => maskTree(frame?.mask ?? null, frame?.dilation ?? 0, frame?.info.sum ?? 0),
    table: () => frame === null ? null : {
      caption: t('nonvisual.table.maskCaption'),
      headers: [t('nonvisual.table.coefficient'), t('nonvisual.table.exact'), t('nonvisual.table.decimal')],
      count: frame.mask.length,
      row: (k) => [`a${k}`, coefficientLabel(frame!.mask[k]!), localNumber(frame!.mask[k]!, 8)],
    },
  });
  regions.mask.append(maskPanel);

  const access = createCurveAccess(editor, curvePath, readout);
  const description = createLiveDescription(live);

  // + and − zoom, Ctrl with the arrows pans, wherever the focus is in the drawing (a point, the curve, a line end).
  svg.addEventListener('keydown', (event) => {
    const box = svg.getBoundingClientRect();
    const next = keyViewTransform(editor.transform(), event, [box.width, box.height]);
    if (next === null) return;
    event.preventDefault();
    editor.setView(next);
  });

  return {
    render(nextState, nextFrame) {
      const changed = nextFrame !== frame;
      [state, frame] = [nextState, nextFrame];
      description.render(nextState, nextFrame);
      if (!changed) return;
      access.update(curve);
      for (const bar of [curveBar, phiBar, maskBar]) bar.refresh();
    },
  };
}
