import { curvePoints, type Ends } from '../curve';
import type { Mask } from '../types';

/**
 * The curve's basis functions at the drawn parameters: the limit curve is linear in the control points, so
 * curvePoints of the unit polygon e_j is column j. `values[r·n + j]` is basis function j at drawn point r.
 */
export interface CurveBasis {
  readonly n: number;
  /** Drawn points per curve: n·M^level closed, (n − L + 1)·M^level + 1 open. */
  readonly rows: number;
  readonly closed: boolean;
  readonly density: number;
  readonly values: Float64Array;
  /** For each row, the columns that are not zero there (a few: φ has compact support). */
  readonly columns: readonly Int32Array[];
}

export function curveBasis(n: number, mask: Mask, level: number, options: { readonly closed: boolean; readonly ends?: Ends }): CurveBasis {
  const unit = new Float64Array(2 * n);
  let rows = 0;
  let values = new Float64Array(0);
  // Two columns per call: e_j in x and e_(j+1) in y.
  for (let j = 0; j < n; j += 2) {
    unit.fill(0);
    unit[2 * j] = 1;
    if (j + 1 < n) unit[2 * (j + 1) + 1] = 1;
    const curve = curvePoints(unit, mask, level, { closed: options.closed, ends: options.ends ?? 'free' });
    if (j === 0) {
      rows = curve.length / 2;
      values = new Float64Array(rows * n);
    }
    for (let r = 0; r < rows; r++) {
      values[r * n + j] = curve[2 * r]!;
      if (j + 1 < n) values[r * n + j + 1] = curve[2 * r + 1]!;
    }
  }
  const columns: Int32Array[] = [];
  for (let r = 0; r < rows; r++) {
    const list: number[] = [];
    for (let j = 0; j < n; j++) if (values[r * n + j] !== 0) list.push(j);
    columns.push(Int32Array.from(list));
  }
  return { n, rows, closed: options.closed, density: mask.dilation ** level, values, columns };
}
