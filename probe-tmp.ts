import { blendingBBasis } from './src/core/bbasis';
import { bsplineMask } from './src/core/masks/bspline';
import { gppMask } from './src/core/masks/gpp';
import { pitolliMask } from './src/core/masks/pitolli';
import type { Mask } from './src/core/types';
function check(name: string, mask: Mask, len: number) {
  try {
    const { basis } = blendingBBasis(mask, 0, len, 2);
    let worst = 0, neg = 0, epi = 0; const last = basis[0]!.length - 1;
    for (let g = 0; g <= last; g++) { let s = 0; for (const b of basis) { s += b[g]!; neg = Math.min(neg, b[g]!); } worst = Math.max(worst, Math.abs(s - 1)); }
    basis.forEach((b, i) => { epi = Math.max(epi, Math.abs(b[0]! - (i === 0 ? 1 : 0)), Math.abs(b[last]! - (i === basis.length - 1 ? 1 : 0))); });
    if (worst > 1e-11 || neg < -1e-11 || epi > 1e-11) console.log(name, len, 'sum', worst.toExponential(1), 'min', neg.toExponential(1), 'epi', epi.toExponential(1));
  } catch (e) { console.log(name, len, String(e).slice(0, 90)); }
}
for (const len of [1, 3, 30]) {
  for (let N = 0; N <= 12; N++) for (let M = 2; M <= 5; M++) check(`bspline(${N},${M})`, bsplineMask(N, M), len);
  for (let N = 2; N <= 12; N++) for (const M of [2, 3]) for (const h of [0.05, 0.5, 1, ...(M === 2 ? [1.5, 1.95] : [])]) check(`pitolli(${h},${N},${M})`, pitolliMask(h, N, M), len);
  for (let m = 2; m <= 10; m++) for (const dh of [0.05, 0.5, 1, 2, 4]) check(`gpp(${m},${m - 1 + dh})`, gppMask(m, m - 1 + dh), len);
  for (let m = 4; m <= 10; m++) for (const l of [-2, 0, 2, 4, 6]) for (const dh of [0.05, 1, 4]) { const b = m - 2 + Math.log2(1 + 2 ** (l - 1)); check(`gpp(${m},${(b + dh).toFixed(2)},${l})`, gppMask(m, b + dh, l), len); }
}
