import type { CurveConversion, CurveSource } from './conversion';
import type { CurveExportOptions } from './options';

export interface ConvertRequest {
  readonly id: number;
  readonly source: CurveSource;
  readonly options: CurveExportOptions;
  /** Also the polyline within the tolerance, which only DXF holds. */
  readonly polyline: boolean;
}

export type ConvertResponse =
  | { readonly id: number; readonly ok: true; readonly conversion: CurveConversion; readonly polyline: Float64Array | null }
  | { readonly id: number; readonly ok: false; readonly error: string };
