import { MAX_EXPORT_FIT_MS } from '../../core/budgets';
import type { AppState } from '../../state/types';
import type { CurveConverter } from '../exportCurve/convertClient';
import { curveSourceOf } from '../exportCurve/curveFile';
import { DEFAULT_CURVE_EXPORT } from '../exportCurve/options';
import { drawingBox, OUTPUT_SIZE, type CurveDrawing } from './svgDocument';

/**
 * The drawing with its live curve as cubic Béziers (Export curve's conversion, in its worker), within 0.1 px of
 * the exact curve at the 800 px the file is drawn at. A curve drawn as dots, or one that cannot be converted
 * (a scheme without a continuous limit), or whose fit takes longer than MAX_EXPORT_FIT_MS (a polygon of hundreds of
 * points), keeps its points: the file is never held up for long.
 */
export async function withCubics(drawing: CurveDrawing, state: AppState, converter: CurveConverter): Promise<CurveDrawing> {
  if (drawing.curve === null || drawing.unjoined === true) return drawing;
  const box = drawingBox(drawing.points, drawing.curve, (drawing.overlays ?? []).map((o) => o.curve));
  const tolerance = (DEFAULT_CURVE_EXPORT.tolerance * Math.max(box.width, box.height)) / OUTPUT_SIZE;
  const options = { ...DEFAULT_CURVE_EXPORT, tolerance, toleranceUnit: 'design' as const };
  let timer: ReturnType<typeof setTimeout> | undefined;
  const late = new Promise<null>((resolve) => {
    timer = setTimeout(() => resolve(null), MAX_EXPORT_FIT_MS);
  });
  const response = await Promise.race([converter.convert({ source: curveSourceOf(state), options, polyline: false }), late]);
  clearTimeout(timer);
  return response?.ok === true ? { ...drawing, bezier: response.conversion.path.segments } : drawing;
}
