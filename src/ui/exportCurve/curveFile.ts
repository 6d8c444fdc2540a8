import { makeMask } from '../../schemes/index';
import { t } from '../../i18n/catalog';
import type { AppState } from '../../state/types';
import { schemeParamsText } from '../format/scheme';
import type { DrawingPalette } from '../toolbar/svgDocument';
import { designFileStem } from '../toolbar/fileName';
import type { CurveConversion, CurveSource } from './conversion';
import { curveDxf } from './dxfCurve';
import { FILE_EXTENSIONS, type CurveExportOptions, type CurveFormat } from './options';
import { polylineWithin } from './polyline';
import { curveSvg, svgPathData } from './svgCurve';
import { curveTikz } from './tikzCurve';

/** The design's live curve as the dialog converts it. Throws a RangeError for a scheme that has no mask. */
export function curveSourceOf(state: AppState): CurveSource {
  const { design } = state;
  return {
    points: design.points,
    mask: makeMask(design.scheme),
    closed: design.closed,
    ends: design.closed ? 'free' : design.ends,
    label: t('exportCurve.legend.curve', { params: schemeParamsText(design.scheme) }),
  };
}

/** The whole file in the chosen format. */
export function curveFileText(conversion: CurveConversion, options: CurveExportOptions, palette: DrawingPalette, polyline: Float64Array | null = null): string {
  if (options.format === 'svg') return curveSvg(conversion, options, palette);
  if (options.format === 'tikz') return curveTikz(conversion, options);
  return curveDxf(conversion, polyline ?? polylineWithin(conversion.source, conversion.tolerance), options);
}

/** What Copy puts on the clipboard: the SVG path's d, the TikZ code, or the DXF file. */
export function curveCopyText(conversion: CurveConversion, options: CurveExportOptions, palette: DrawingPalette, polyline: Float64Array | null = null): string {
  return options.format === 'svg' ? svgPathData(conversion) : curveFileText(conversion, options, palette, polyline);
}

export function curveFileName(state: AppState, format: CurveFormat): string {
  return `${designFileStem(state.design.scheme)}-curve.${FILE_EXTENSIONS[format]}`;
}
