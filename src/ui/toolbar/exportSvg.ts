import { sideCaptions } from '../../state/compare/figures';
import { createCompareSide } from '../../state/compare/side';
import { figureById, figureLabel } from '../../state/figures';
import type { AppState } from '../../state/types';
import { figureSubject, type ShowView } from '../../state/view/show';
import type { FrameResult } from '../../worker/protocol';
import { schemeName, schemeParamsText } from '../format/scheme';
import { withLightTheme } from '../theme';
import { drawingOf } from './drawingOf';
import { standaloneCopy } from './inlineStyles';
import { panelChart, type PanelSide } from './panelViews';
import { panelsSvgDocument, type ChartMarkup } from './panelsSvg';
import { t } from '../../i18n/catalog';
import { figureCaption, figureTitle, sideCaptionText } from '../format/figureText';
import { curveSvgDocument, type DrawingPalette } from './svgDocument';
import { createCurveConverter, type CurveConverter } from '../exportCurve/convertClient';
import { withCubics } from './drawingCubics';

/** Started on the first export: the fit runs in its worker, off the page. */
let converter: CurveConverter | null = null;

const SIDE_NAMES: Readonly<Record<PanelSide, () => string>> = { left: () => t('modes.left'), right: () => t('modes.right') };

/** The charts a side-by-side figure is about (S f for Fig. 7), as standalone copies in the light palette. */
function chartsOf(doc: Document, side: PanelSide, views: readonly ShowView[]): ChartMarkup[] {
  return withLightTheme(doc, () =>
    views.flatMap((view) => {
      if (view === 'curve') return [];
      const svg = panelChart(doc, side, view);
      if (svg === null) return [];
      const box = svg.getBoundingClientRect();
      return [{ markup: new XMLSerializer().serializeToString(standaloneCopy(svg)), width: box.width, height: box.height }];
    }),
  );
}

/**
 * What Export SVG writes: the one design as drawn, or side by side both panels in one file, each with its scheme,
 * its drawing, its caption and the charts its figure is about, under the figure's title and caption. The live
 * curves are written as cubic Béziers.
 */
export async function svgExportOf(state: AppState, frame: FrameResult | null, link: string, palette: DrawingPalette, doc: Document): Promise<string> {
  converter ??= createCurveConverter();
  const fitted = converter;
  const right = createCompareSide()(state);
  if (right === null) return curveSvgDocument(await withCubics(drawingOf(state, frame, link), state, fitted), palette);
  const { figure: id, part } = state.teach.lessons;
  const figure = id === null ? null : figureById(id);
  const captions = sideCaptions(figure, part, state.design);
  const views = figure === null ? [] : figureSubject(figure.id);
  // The charts are read off the page now, before any wait.
  const charts = { left: chartsOf(doc, 'left', views), right: chartsOf(doc, 'right', views) };
  const panel = async (side: PanelSide, sideState: AppState, sideFrame: FrameResult | null) => ({
    heading: `${SIDE_NAMES[side]()} · ${schemeName(sideState.design.scheme)}: ${schemeParamsText(sideState.design.scheme)}`,
    drawing: await withCubics(drawingOf(sideState, sideFrame, link), sideState, fitted),
    caption: captions === null || figure === null ? null : sideCaptionText(figure.id, side, captions[side]),
    charts: charts[side],
  });
  const title = figure === null ? t('modes.sideBySide') : `${figureLabel(figure.id)}: ${figureTitle(figure)}`;
  // One after the other: the converter answers only its newest request.
  const left = await panel('left', state, frame);
  return panelsSvgDocument([left, await panel('right', right, right.frame.result)], { title, caption: figure === null ? null : figureCaption(figure), link }, palette);
}
