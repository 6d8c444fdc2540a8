// 2^(j/32), j = 0 … 32, correctly rounded (computed once in 60-digit decimal arithmetic).
const TABLE = [
  1.0, 1.0218971486541166, 1.0442737824274138, 1.0671404006768237, 1.0905077326652577, 1.1143867425958924,
  1.1387886347566916, 1.1637248587775775, 1.189207115002721, 1.215247359980469, 1.241857812073484,
  1.2690509571917332, 1.2968395546510096, 1.3252366431597413, 1.3542555469368927, 1.383909881963832,
  1.4142135623730951, 1.4451808069770467, 1.4768261459394993, 1.5091644275934228, 1.5422108254079407,
  1.5759808451078865, 1.6104903319492543, 1.645755478153965, 1.681792830507429, 1.718619298122478,
  1.7562521603732995, 1.7947090750031072, 1.8340080864093424, 1.8741676341103, 1.9152065613971474,
  1.9571441241754002, 2.0,
];
const LN2 = 0.6931471805599453;

/**
 * 2^x from + − × ÷ alone, so that every JavaScript engine gives the same bits (Math.pow differs
 * between V8 versions in the last place, and the GPP masks (16), (20) are powers of two).
 * Accurate to about one ulp.
 */
export function exp2(x: number): number {
  if (!Number.isFinite(x)) return x > 0 ? Infinity : x < 0 ? 0 : NaN;
  const n = Math.floor(x);
  const f = x - n;
  const j = Math.round(f * 32);
  const t = (f - j / 32) * LN2;
  // |t| ≤ ln2/64, so eight Taylor terms leave a truncation error below 1e-20.
  let p = 1 / 40320;
  for (const c of [1 / 5040, 1 / 720, 1 / 120, 1 / 24, 1 / 6, 1 / 2, 1, 1]) p = p * t + c;
  return TABLE[j]! * p * powerOfTwo(n);
}

function powerOfTwo(n: number): number {
  // Split so that neither factor overflows or underflows before the product does.
  const half = Math.trunc(n / 2);
  return 2 ** half * 2 ** (n - half);
}
