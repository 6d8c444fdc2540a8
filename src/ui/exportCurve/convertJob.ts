import { convertCurve } from './conversion';
import type { ConvertRequest, ConvertResponse } from './convertProtocol';
import { polylineWithin } from './polyline';

/** One conversion, its failure as the message to show: the same in the worker and on the page. */
export function runConversion(request: ConvertRequest): ConvertResponse {
  try {
    const conversion = convertCurve(request.source, request.options);
    const polyline = request.polyline ? polylineWithin(request.source, conversion.tolerance) : null;
    return { id: request.id, ok: true, conversion, polyline };
  } catch (error) {
    return { id: request.id, ok: false, error: error instanceof Error ? error.message : String(error) };
  }
}
