import { coefficientLabel } from '../format/coefficient';
import { list, t } from '../../i18n/catalog';
import { intervalText, localNumber, numberList } from '../format/localNumber';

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
    places.push(i === j ? `x = ${localNumber(x[i]!)}` : intervalText(localNumber(x[i]!), localNumber(x[j]!)));
    i = j;
  }
  return places;
}

/** The φ chart's text alternative: its support and its maximum, with where it is reached. */
export function phiText(x: ArrayLike<number>, y: ArrayLike<number>, support: readonly [number, number]): string {
  let max = -Infinity;
  for (let i = 0; i < y.length; i++) if (y[i]! > max) max = y[i]!;
  if (y.length === 0 || !Number.isFinite(max)) return t('charts.phi.none');
  const places = maximumPlaces(x, y, max);
  const where =
    places.length > MAX_NAMED
      ? t('charts.phi.atPlaces', { count: places.length })
      : list(places.map((place) => (place.startsWith('[') ? t('charts.phi.on', { place }) : t('charts.phi.at', { place }))));
  return t('charts.phi.text', { first: localNumber(support[0]), last: localNumber(support[1]), max: localNumber(max), where });
}

/** The mask chart's text alternative: every coefficient's value, the dilation and the sum. */
export function maskText(mask: ArrayLike<number>, dilation: number, sum: number): string {
  if (mask.length === 0) return t('charts.mask.none');
  const values = numberList(Array.from(mask, (value, k) => `a${k} = ${coefficientLabel(value)}`));
  return t('charts.mask.text', { count: mask.length, dilation: String(dilation), sum: localNumber(sum), values });
}
