import type { Point } from '../../state/types';
import { t } from '../../i18n/catalog';
import { localDigits, pairText } from '../format/localNumber';

/** Spoken coordinates keep four decimals: the grid points are stored on, and short enough to listen to. */
const spoken = (value: number): string => localDigits(String(Number(value.toFixed(4)) + 0));

/** A handle's accessible name: which point, and where it is ("Control point 3 at (0.5, 0.6667)"). */
export function handleLabel(index: number, point: Point): string {
  return t('editor.handle', { n: String(index + 1), point: spokenPoint(point) });
}

/** Where a point is, in the words an announcement uses. */
export function spokenPoint([x, y]: Point): string {
  return pairText(spoken(x), spoken(y));
}
