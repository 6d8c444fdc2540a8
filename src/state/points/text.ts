import type { Failure } from '../result';
import type { Point } from '../types';
import { parsePointsCsv } from './csv';
import { parseSvgPath, polygonFromSvg, type Affine } from './svgPath';

/** Points for the design from pasted or imported text; `closed` is set when an SVG path says it. */
export type ImportedPoints = { readonly ok: true; readonly points: readonly Point[]; readonly closed?: boolean; readonly from: string } | Failure;

/** Whether text looks like an SVG path's d rather than a list of numbers: it starts with a moveto. */
export function looksLikePath(text: string): boolean {
  return /^\s*[Mm]/.test(text);
}

/** The polygon of an SVG path's d (with the transforms above it), or why it was refused. */
export function pointsFromPath(d: string, toRoot?: Affine): ImportedPoints {
  const path = parseSvgPath(d);
  if (!path.ok) return { ok: false, error: `The SVG path was not used: ${path.error}. Nothing was changed.` };
  const polygon = polygonFromSvg(path.points, toRoot);
  if (!polygon.ok) return { ok: false, error: `The SVG path was not used: ${polygon.error}. Nothing was changed.` };
  return { ok: true, points: polygon.points, closed: path.closed, from: `an SVG path (${path.closed ? 'closed' : 'open'})` };
}

/** Points from pasted text: an SVG path's d when it starts with M, else CSV lines (x,y or tab-separated). */
export function pointsFromText(text: string): ImportedPoints {
  if (looksLikePath(text)) return pointsFromPath(text.trim());
  const csv = parsePointsCsv(text);
  return csv.ok ? { ok: true, points: csv.points, from: 'the pasted lines' } : csv;
}
