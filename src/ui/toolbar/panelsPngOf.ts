import { sideCaptions } from '../../state/compare/figures';
import { compareDesign } from '../../state/compare/side';
import { figureById, figureLabel } from '../../state/figures';
import type { AppState, Scheme } from '../../state/types';
import { figureSubject, type ShowView } from '../../state/view/show';
import { schemeName, schemeParamsText } from '../format/scheme';
import { withLightTheme } from '../theme';
import { composePanelsPng, type PngPanel } from './exportPanelsPng';
import type { LegendSample } from './exportPng';
import { t } from '../../i18n/catalog';
import { figureCaption, figureTitle, sideCaptionText } from '../format/figureText';
import { panelChart, type PanelSide } from './panelViews';

const EDITORS: Readonly<Record<PanelSide, string>> = { left: '.editor:not(.second-editor)', right: '.second-editor' };

/** The entries of a side's editor legend: each sample's SVG and its text. */
function legendOf(editor: Element): LegendSample[] {
  return [...editor.querySelectorAll<HTMLLIElement>('.editor-legend-list li')].flatMap((item) => {
    const sample = item.querySelector('svg');
    return sample === null ? [] : [{ sample, label: item.textContent ?? '' }];
  });
}

/**
 * Export PNG side by side: both panels as drawn, each with its legend, caption, φ and mask and, for a figure about
 * S f, its S f chart; null when side by side is off or an editor is missing from the page.
 */
export function panelsPngOf(state: AppState, doc: Document): Promise<Blob> | null {
  const right = compareDesign(state.design);
  if (right === null) return null;
  const { figure: id, part } = state.teach.lessons;
  const figure = id === null ? null : figureById(id);
  const captions = sideCaptions(figure, part, state.design);
  const subject = figure === null ? [] : figureSubject(figure.id);
  const views: Exclude<ShowView, 'curve'>[] = ['phi', 'mask', ...(subject.includes('sf') ? (['sf'] as const) : [])];
  const schemes: Readonly<Record<PanelSide, Scheme>> = { left: state.design.scheme, right: right.scheme };
  const panels: PngPanel[] = [];
  for (const side of ['left', 'right'] as const) {
    const region = doc.querySelector(EDITORS[side]);
    const editor = region?.querySelector<SVGSVGElement>('svg.editor-canvas') ?? null;
    if (region === null || editor === null) return null;
    panels.push({
      heading: `${t(side === 'left' ? 'modes.left' : 'modes.right')} · ${schemeName(schemes[side])}: ${schemeParamsText(schemes[side])}`,
      editor,
      legend: legendOf(region),
      caption: captions === null || figure === null ? null : sideCaptionText(figure.id, side, captions[side]),
      charts: views.flatMap((view) => panelChart(doc, side, view) ?? []),
    });
  }
  const title = figure === null ? t('modes.sideBySide') : `${figureLabel(figure.id)}: ${figureTitle(figure)}`;
  // The views' styles are copied before the first await: in the light theme, for a picture on white.
  return withLightTheme(doc, () => composePanelsPng(panels, { title, caption: figure === null ? null : figureCaption(figure) }));
}
