import { t } from '../../i18n/catalog';
/**
 * The y range of a chart whose values may be tiny (1e-310·x) or huge (1e308·sin x): d3's ticks fail on spans
 * near the ends of double precision, so such values are drawn in units of 10^exponent, and the axis says so.
 */
export type ValueScale =
  | { readonly ok: true; readonly exponent: number; readonly low: number; readonly high: number; readonly scale: (v: number) => number }
  | { readonly ok: false; readonly reason: string };

/** Values whose size lies between 10^-PLAIN and 10^PLAIN are drawn as they are. */
const PLAIN = 6;

/** v·10^(−exponent), in two steps so that neither factor overflows or underflows (10^310 does not exist). */
function scaler(exponent: number): (v: number) => number {
  if (exponent === 0) return (v) => v;
  const half = Math.trunc(exponent / 2);
  const first = 10 ** -half;
  const second = 10 ** -(exponent - half);
  return (v) => v * first * second;
}

/** The range that shows every finite value of the series, or why there is none to show. */
export function valueScale(series: readonly ArrayLike<number>[]): ValueScale {
  let largest = 0;
  let finite = 0;
  for (const values of series) {
    for (let i = 0; i < values.length; i++) {
      const v = values[i]!;
      if (v === Infinity || v === -Infinity) {
        return { ok: false, reason: t('charts.range.overflow') };
      }
      if (Number.isFinite(v)) {
        finite++;
        largest = Math.max(largest, Math.abs(v));
      }
    }
  }
  if (finite === 0) return { ok: false, reason: t('charts.range.infinite') };
  const magnitude = largest === 0 ? 0 : Math.floor(Math.log10(largest));
  const exponent = Math.abs(magnitude) < PLAIN ? 0 : magnitude;
  const scale = scaler(exponent);
  let low = Infinity;
  let high = -Infinity;
  for (const values of series) {
    for (let i = 0; i < values.length; i++) {
      const v = values[i]!;
      if (!Number.isFinite(v)) continue;
      const s = scale(v);
      low = Math.min(low, s);
      high = Math.max(high, s);
    }
  }
  return { ok: true, exponent, low, high, scale };
}
