import { coefficientLabel } from '../format/coefficient';
import { formatNumber } from '../../text/number';

/** Samples within this share of the maximum count as attaining it (a plateau, as the box function has). */
const PLATEAU_SHARE = 1e-9;
/** More separate maxima than this are summed up as a count. */
const MAX_NAMED = 3;

/** Where a function's samples reach their maximum: one "x = …" per run of equal maxima, "on [a, b]" for a plateau. */
function maximumPlaces(x: ArrayLike<number>, y: ArrayLike<number>, max: number): string[] {
  const tolerance = Math.abs(max) * PLATEAU_SHARE;
  const places: string[] = [];
  for (let i = 0; i < y.length; i++) {
    if (!(max - y[i]! <= tolerance)) continue;
    let j = i;
    while (j + 1 < y.length && max - y[j + 1]! <= tolerance) j++;
    places.push(i === j ? `x = ${formatNumber(x[i]!)}` : `[${formatNumber(x[i]!)}, ${formatNumber(x[j]!)}]`);
    i = j;
  }
  return places;
}

/** The φ chart's text alternative: its support and its maximum, with where it is reached. */
export function phiText(x: ArrayLike<number>, y: ArrayLike<number>, support: readonly [number, number]): string {
  let max = -Infinity;
  for (let i = 0; i < y.length; i++) if (y[i]! > max) max = y[i]!;
  if (y.length === 0 || !Number.isFinite(max)) return 'No φ is drawn for this scheme.';
  const places = maximumPlaces(x, y, max);
  const where =
    places.length > MAX_NAMED
      ? `at ${places.length} places`
      : places.map((place) => (place.startsWith('[') ? `on ${place}` : `at ${place}`)).join(' and ');
  return `φ has support [${formatNumber(support[0])}, ${formatNumber(support[1])}] and maximum ${formatNumber(max)} ${where}.`;
}

/** The mask chart's text alternative: every coefficient's value, the dilation and the sum. */
export function maskText(mask: ArrayLike<number>, dilation: number, sum: number): string {
  if (mask.length === 0) return 'No mask is drawn for this scheme.';
  const values = Array.from(mask, (value, k) => `a${k} = ${coefficientLabel(value)}`).join(', ');
  return `${mask.length} mask coefficients, dilation M = ${dilation}, sum ${formatNumber(sum)}: ${values}.`;
}
