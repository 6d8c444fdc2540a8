/** What the Export curve dialog asks for: the file's format, the tolerance and its unit, the size and what it holds. */
export type CurveFormat = 'svg' | 'dxf' | 'tikz';
export type ToleranceUnit = 'px' | 'mm' | 'design';
export type SizeUnit = 'mm' | 'px';
export type CurveInclude = 'curve' | 'figure';

export interface CurveExportOptions {
  readonly format: CurveFormat;
  readonly tolerance: number;
  readonly toleranceUnit: ToleranceUnit;
  /** The drawing's longer side, margin included. */
  readonly size: number;
  readonly sizeUnit: SizeUnit;
  readonly include: CurveInclude;
}

/** 0.1 px on an 800 px drawing: finer than a screen shows, and what the issue measures the fit at. */
export const DEFAULT_CURVE_EXPORT: CurveExportOptions = Object.freeze({
  format: 'svg',
  tolerance: 0.1,
  toleranceUnit: 'px',
  size: 800,
  sizeUnit: 'px',
  include: 'curve',
});

/** CSS pixels per millimetre: 96 per inch. */
export const PX_PER_MM = 96 / 25.4;

export const FORMATS: readonly CurveFormat[] = ['svg', 'dxf', 'tikz'];
export const TOLERANCE_UNITS: readonly ToleranceUnit[] = ['px', 'mm', 'design'];
export const SIZE_UNITS: readonly SizeUnit[] = ['px', 'mm'];
export const INCLUDES: readonly CurveInclude[] = ['curve', 'figure'];

export const FILE_EXTENSIONS: Readonly<Record<CurveFormat, string>> = { svg: 'svg', dxf: 'dxf', tikz: 'tex' };
export const MIME_TYPES: Readonly<Record<CurveFormat, string>> = { svg: 'image/svg+xml', dxf: 'image/vnd.dxf', tikz: 'application/x-tex' };
