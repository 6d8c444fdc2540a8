/**
 * Whether h > m − 2 + log2(1 + 2^(l−1)), the range of the GPP (m, h, l) mask (20), decided exactly for the
 * doubles given: the bound is computed in 200-bit fixed point, so that an h one unit in the last place
 * above the true bound is accepted and one below refused (a double-precision bound can round either way).
 */
export function aboveGpp4Bound(m: number, h: number, l: number): boolean {
  if (l === 1) return h > m - 1;
  const y = fix(l) - ONE;
  const rest = fix(h) - BigInt(m - 2) * ONE;
  // Far from 0, log2(1 + 2^y) is y or 0 to within 2^−149, and h − (m − 2) − (y or 0) is 0 or far larger.
  if (y > 150n * ONE) return rest - y > 0n;
  if (y < -150n * ONE) return rest > 0n;
  return rest - log2OnePlusPow2(y) > MARGIN;
}

const P = 200n;
const ONE = 1n << P;
// The series below are summed to 2^−200 or better; a difference above this is certain.
const MARGIN = 1n << (P - 150n);
const LN2 = lnTwo();

/** x·2^200 rounded to an integer (exact for every double from 2^−148 up to 2^64). */
function fix(x: number): bigint {
  return BigInt(Math.round(x * 2 ** 200));
}

/** ln 2 = Σ_(k≥1) 1/(k·2^k). */
function lnTwo(): bigint {
  let sum = 0n;
  for (let k = 1n; k <= P + 8n; k++) sum += ONE / (k << k);
  return sum;
}

/** e^z for 0 ≤ z < 1 (fixed point), by its Taylor series. */
function exp(z: bigint): bigint {
  let term = ONE;
  let sum = ONE;
  for (let n = 1n; term !== 0n; n++) {
    term = (term * z) / (ONE * n);
    sum += term;
  }
  return sum;
}

/** ln v for 1 ≤ v < 2 (fixed point): 2 atanh(t), t = (v − 1)/(v + 1) ≤ 1/3. */
function ln(v: bigint): bigint {
  const t = ((v - ONE) * ONE) / (v + ONE);
  const t2 = (t * t) / ONE;
  let power = t;
  let sum = 0n;
  for (let k = 1n; power !== 0n; k += 2n) {
    sum += power / k;
    power = (power * t2) / ONE;
  }
  return 2n * sum;
}

/** log2(1 + 2^y) for |y| ≤ 150 (fixed point). */
function log2OnePlusPow2(y: bigint): bigint {
  const n = y >= 0n ? y / ONE : -((-y + ONE - 1n) / ONE);
  const f = y - n * ONE;
  const pow = exp((f * LN2) / ONE);
  const u = ONE + (n >= 0n ? pow << n : pow >> -n);
  const k = BigInt(u.toString(2).length) - 1n - P;
  const v = k >= 0n ? u >> k : u << -k;
  return k * ONE + (ln(v) * ONE) / LN2;
}
