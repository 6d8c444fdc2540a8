/** The arguments x = t − k of φ that take part at t: every x in [0, L] that differs from t by a whole number. */
export function phiArguments(t: number, support: number): number[] {
  const fraction = t - Math.floor(t);
  const xs: number[] = [];
  for (let x = fraction; x <= support + 1e-9; x += 1) xs.push(Math.min(x, support));
  return xs;
}
