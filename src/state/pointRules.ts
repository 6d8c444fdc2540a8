import { MAX_COORDINATE, POINT_GRID } from '../core/budgets';
import type { Point } from './types';
import { t } from '../i18n/catalog';

const GRID_STEPS = Math.round(1 / POINT_GRID);

/** A point on the 1e-4 grid; dividing by 10⁴ (not multiplying by 1e-4) gives exactly the double "0.6667" names. */
export function roundPoint([x, y]: Point): Point {
  return [Math.round(x * GRID_STEPS) / GRID_STEPS + 0, Math.round(y * GRID_STEPS) / GRID_STEPS + 0];
}

export function pointError(point: Point): string | null {
  if (!Number.isFinite(point[0]) || !Number.isFinite(point[1])) return t('refuse.edit.pointFinite', { x: String(point[0]), y: String(point[1]) });
  if (Math.abs(point[0]) > MAX_COORDINATE || Math.abs(point[1]) > MAX_COORDINATE) return t('refuse.edit.pointLarge');
  return null;
}

export function indexError(index: number, count: number, what: string): string | null {
  if (Number.isInteger(index) && index >= 0 && index < count) return null;
  return t('refuse.edit.index', { what, index: String(index), last: String(count - 1) });
}
