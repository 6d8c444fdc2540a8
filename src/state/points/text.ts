import { t } from '../../i18n/catalog';
import { MAX_COORDINATE, MAX_POINTS } from '../../core/budgets';
import type { Failure } from '../result';
import type { Point } from '../types';
import { parsePointsCsv } from './csv';
import { readSubpaths, type RawSubpath } from './curvePath';
import { importSubpaths, nodeFrame, type Frame, type ImportedPath } from './importedPath';
import { IDENTITY, type Affine } from './svgPath';

/** Points for the design from pasted or imported text; `closed` is set when an SVG path says it. */
export type ImportedPoints = { readonly ok: true; readonly points: readonly Point[]; readonly closed?: boolean; readonly from: string } | Failure;

/** A path with curves or several subpaths: kept to choose from and fit a polygon to, rather than used as points. */
export type ImportedCurves = { readonly ok: true; readonly path: ImportedPath; readonly note: string };

export type Imported = ImportedPoints | ImportedCurves;

/** Whether text looks like an SVG path's d rather than a list of numbers: it starts with a moveto. */
export function looksLikePath(text: string): boolean {
  return /^\s*[Mm]/.test(text);
}

const notUsed = (error: string): Failure => ({ ok: false, error: t('curvesIn.notUsed', { error }) });

function rangeError(subpaths: readonly RawSubpath[], frame: Frame): string | null {
  for (const sub of subpaths) {
    for (const [x, y] of sub.nodes) {
      const v = frame[0] + frame[1] - y;
      if (!(Math.abs(x) <= MAX_COORDINATE && Math.abs(v) <= MAX_COORDINATE)) return t('curvesIn.tooLarge', { x: String(x), y: String(v) });
    }
  }
  return null;
}

/** How the flip is said: mirrored within the frame, or (frame [0, 0], Ripplet's own file) the design's coordinates. */
export function yUpNote(frame: Frame): string {
  if (frame[0] === 0 && frame[1] === 0) return t('curvesIn.yUpOwn');
  return t('curvesIn.yUpFrame', { top: String(Number(frame[0].toPrecision(6))), bottom: String(Number(frame[1].toPrecision(6))) });
}

/**
 * What an SVG path's d gives (with the transforms above it, `toRoot`): one subpath of straight segments is a
 * polygon at once; curves or several subpaths are kept to choose from and fit. SVG's y points down and the
 * editor's up, so y becomes top + bottom − y within `frame` (by default the nodes' own y range): the shape looks
 * as the SVG draws it and keeps its numbers' range.
 */
export function pointsFromPath(d: string, toRoot: Affine = IDENTITY, frame?: Frame, from = t('curvesIn.pastedPath')): Imported {
  const read = readSubpaths(d, toRoot);
  if (!read.ok) return notUsed(read.error);
  return pointsFromSubpaths(read.subpaths, frame, from);
}

/** pointsFromPath for subpaths already read (an SVG file's shapes, each with its own transform). */
export function pointsFromSubpaths(subpaths: readonly RawSubpath[], frame: Frame | undefined, from: string): Imported {
  if (subpaths.length === 0) return notUsed(t('curvesIn.noPath'));
  const box = frame ?? nodeFrame(subpaths);
  const range = rangeError(subpaths, box);
  if (range !== null) return notUsed(range);
  const imported = importSubpaths(subpaths, box);
  const only = imported[0]!;
  if (imported.length === 1 && !only.curved) {
    if (only.nodes.length > MAX_POINTS) return notUsed(t('curvesIn.tooManyPoints', { max: String(MAX_POINTS) }));
    const closure = t(only.closed ? 'curvesIn.closed' : 'curvesIn.open');
    return { ok: true, points: only.nodes, closed: only.closed, from: t('curvesIn.polygonFrom', { from, closure, yUp: yUpNote(box) }) };
  }
  return { ok: true, path: { subpaths: imported, chosen: 0, from }, note: t('curvesIn.imported', { count: imported.length, from, yUp: yUpNote(box) }) };
}

/** Points from pasted text: an SVG path's d when it starts with M, else CSV lines (x,y or tab-separated). */
export function pointsFromText(text: string): Imported {
  if (looksLikePath(text)) return pointsFromPath(text.trim());
  const csv = parsePointsCsv(text);
  return csv.ok ? { ok: true, points: csv.points, from: t('curvesIn.pastedLines') } : csv;
}
