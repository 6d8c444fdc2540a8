import type { Box } from '../toolbar/svgDocument';
import { PX_PER_MM, type CurveExportOptions, type SizeUnit, type ToleranceUnit } from './options';

/** How design coordinates land on the exported page: the design box and the page units per design unit. */
export interface PageMap {
  readonly box: Box;
  /** Page pixels (CSS px, 96 per inch) per design unit. */
  readonly pxPerUnit: number;
  /** The page's size in CSS px. */
  readonly width: number;
  readonly height: number;
}

/** The box scaled so that its longer side is `size` in `unit`. */
export function pageMap(box: Box, size: number, unit: SizeUnit): PageMap {
  const sizePx = unit === 'mm' ? size * PX_PER_MM : size;
  const pxPerUnit = sizePx / Math.max(box.width, box.height);
  return { box, pxPerUnit, width: box.width * pxPerUnit, height: box.height * pxPerUnit };
}

/** The tolerance in design units: px and mm are measured on the page at the export size. */
export function designTolerance(options: Pick<CurveExportOptions, 'tolerance' | 'toleranceUnit'>, map: PageMap): number {
  const unit: ToleranceUnit = options.toleranceUnit;
  if (unit === 'design') return options.tolerance;
  const px = unit === 'mm' ? options.tolerance * PX_PER_MM : options.tolerance;
  return px / map.pxPerUnit;
}

/** A page unit's worth of design units, to write an error in the tolerance's own unit. */
export function inToleranceUnit(designValue: number, unit: ToleranceUnit, map: PageMap): number {
  if (unit === 'design') return designValue;
  const px = designValue * map.pxPerUnit;
  return unit === 'mm' ? px / PX_PER_MM : px;
}

/** Writes numbers with as many decimals as `resolution` (in the same unit) needs, shortest form. */
export function numberWriter(resolution: number): (x: number) => string {
  const digits = Math.min(15, Math.max(1, Math.ceil(-Math.log10(resolution))));
  return (x) => {
    const rounded = Number(x.toFixed(digits));
    return String(rounded === 0 ? 0 : rounded);
  };
}
