/** Columns per viewBox unit the charts keep samples for: two, enough for a chart drawn at up to twice its viewBox size. */
export const COLUMNS_PER_UNIT = 2;

/** The screen x and y of a sample's x and y. */
export interface LineScales {
  readonly x: (value: number) => number;
  readonly y: (value: number) => number;
}

/**
 * SVG path data of the line through the samples (sx(x_i), sy(y_i)), thinned to the drawing's resolution: of the
 * samples whose screen x falls in one column of width `column`, it keeps the first, the lowest, the highest and the
 * last, in sample order. At that resolution the line looks the same (every peak and jump stays), with at most four
 * vertices per column whatever the number of samples. Coordinates are written with two decimals.
 */
export function thinnedLinePath(
  { x, y }: { readonly x: ArrayLike<number>; readonly y: ArrayLike<number> },
  { x: sx, y: sy }: LineScales,
  column: number,
): string {
  if (!(column > 0)) throw new RangeError(`column must be a positive width, got ${column}.`);
  const count = Math.min(x.length, y.length);
  let d = '';
  let emitted = -1;
  const emit = (k: number): void => {
    if (k <= emitted) return;
    emitted = k;
    d += (d === '' ? 'M' : 'L') + sx(x[k]!).toFixed(2) + ',' + sy(y[k]!).toFixed(2);
  };
  let i = 0;
  while (i < count) {
    const first = i;
    const cell = Math.floor(sx(x[i]!) / column);
    let low = i;
    let high = i;
    let lowY = sy(y[i]!);
    let highY = lowY;
    for (i++; i < count && Math.floor(sx(x[i]!) / column) === cell; i++) {
      const v = sy(y[i]!);
      if (v < lowY) {
        low = i;
        lowY = v;
      }
      if (v > highY) {
        high = i;
        highY = v;
      }
    }
    // The kept samples in sample order, each once.
    emit(first);
    emit(Math.min(low, high));
    emit(Math.max(low, high));
    emit(i - 1);
  }
  return d;
}
