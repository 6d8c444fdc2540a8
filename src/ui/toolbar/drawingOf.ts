import { figureLabel } from '../../state/figures';
import { schemesEqual } from '../../state/design';
import type { AppState } from '../../state/types';
import type { FrameResult } from '../../worker/protocol';
import { drawnUnjoined } from '../format/limitKind';
import { schemeName, schemeParamsText } from '../format/scheme';
import { polygonAt, shownLevels } from '../teach/iterations';
import { t } from '../../i18n/catalog';
import type { CurveDrawing, DrawnOverlay } from './svgDocument';

/** The iteration polygons on screen (Figs. 2–3), as the drawing's overlays: earlier levels thin, level k solid. */
function iterationOverlays(state: AppState): DrawnOverlay[] {
  const { shown, level, alone } = state.teach.lessons.iterations;
  if (!shown) return [];
  return shownLevels(level, alone).flatMap((k): DrawnOverlay[] => {
    const polygon = polygonAt(state, k);
    if (polygon === null) return [];
    return [{ label: `level-${k} polygon`, curve: polygon, closed: state.design.closed, style: 'solid', weight: k === level ? 'normal' : 'thin' }];
  });
}

/**
 * What Export SVG draws: the design as the editor shows it — the limit curve (or its unjoined points), the figure's,
 * sweep's and pins' curves and the iteration polygons — with the legend's labels, the parameters and the share link.
 */
export function drawingOf(state: AppState, frame: FrameResult | null, link: string): CurveDrawing {
  const { design } = state;
  const { figure, computed, iterations } = state.teach.lessons;
  const params = `${schemeName(design.scheme)}: ${schemeParamsText(design.scheme)}`;
  const unjoined = frame !== null && drawnUnjoined(frame.info);
  const hidden = iterations.shown && iterations.hideLimit;
  // A series of the live scheme itself (Fig. 6's h = 0.75 under the h = 0.75 design) is the live curve: one path,
  // one legend entry, named for both.
  const twin = hidden || frame === null ? undefined : computed.find((series) => series.pin === undefined && schemesEqual(series.scheme, design.scheme));
  const overlays: DrawnOverlay[] = [
    ...computed.filter((series) => series !== twin).map((series) => ({ label: series.label, curve: series.curve, closed: series.closed, style: series.style, weight: series.weight, ...(series.pin === undefined ? {} : { pin: series.pin }) })),
    ...iterationOverlays(state),
  ];
  const live = t(unjoined ? 'export.limitUnjoined' : 'export.limitCurve', { params: schemeParamsText(design.scheme) });
  return {
    points: design.points,
    closed: design.closed,
    curve: hidden ? null : (frame?.curve ?? null),
    title: t('export.title', { scheme: schemeName(design.scheme), params: schemeParamsText(design.scheme) }),
    overlays,
    curveLabel: twin === undefined ? live : t('export.alsoLine', { live, line: twin.label }),
    unjoined,
    parameters: figure === null ? params : `${figureLabel(figure)} · ${params}`,
    link,
  };
}
