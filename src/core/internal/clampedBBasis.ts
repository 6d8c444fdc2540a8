import type { BBasisBlock, BBasisBlocks } from './types';

type Step = BBasisBlock['steps'][number];

/**
 * The blocks of C for φ = B_m (L = m + 1, n start functions), exactly as far as rounding goes. The blending B-basis
 * is then the clamped B-spline basis (docs/math.md, "Checks"), and the start basis u is the uniform one; inserting
 * α and β m times each into the uniform knots (Boehm) turns u into it. Each insertion is a bidiagonal map with
 * entries in [0, 1], so its inverse is one substitution: the steps and scales of BBasisBlock, with no limit to take
 * and no sign to test. The rows of C alternate in sign (C is the inverse of a totally positive matrix) and each
 * step adds two rows of opposite signs, so the rows lose no digits either, though their entries grow like m!.
 */
export function clampedBBasisBlocks(m: number, n: number): BBasisBlocks {
  const L = m + 1;
  const ranges = n >= 2 * L ? [[0, L], [n - L, L]] : [[0, n]];
  return { n, blocks: ranges.map(([start, size]) => clampedBlock(m, n, start!, size!)) };
}

/** Rows start … start + size − 1 of C. Coordinates have α = 0 and β = n − m, so u_j has the knots j − m … j + 1. */
function clampedBlock(m: number, n: number, start: number, size: number): BBasisBlock {
  const beta = n - m;
  const knots = Array.from({ length: size + m + 1 }, (_, k) => start - m + k);
  const inserts = [...Array<number>(start === 0 ? m : 0).fill(0), ...Array<number>(start + size === n ? m : 0).fill(beta)];
  // The current functions are scales[p]·f_p, with f built from u by the steps so far.
  const scales = new Float64Array(size).fill(1);
  const steps: Step[] = [];
  // The functions of the knot vector that vanish on [α, β] (a prefix of them, from the insertions at α) are dropped.
  let deadLeft = 0;
  for (const t of inserts) {
    const mu = lastKnotAtMost(knots, t);
    const omega = (j: number): number => (j <= mu - m ? 1 : j > mu ? 0 : (t - knots[j]!) / (knots[j + m]! - knots[j]!));
    // Old N_j = ω_j N'_j + (1 − ω_(j+1)) N'_(j+1). At α the new N'_(deadLeft) vanishes on [α, β], so position p
    // (N_(p+deadLeft)) keeps N'_(j+1) and meets p − 1; at β the new last function vanishes, and p meets p + 1.
    const atAlpha = t === 0;
    const dir = atAlpha ? -1 : 1;
    for (let k = 0; k < size; k++) {
      const p = atAlpha ? k : size - 1 - k;
      const j = p + deadLeft;
      const diagonal = atAlpha ? 1 - omega(j + 1) : omega(j);
      const off = atAlpha ? omega(j) : 1 - omega(j + 1);
      const q = p + dir;
      if (off > 0 && q >= 0 && q < size) steps.push({ target: p, source: q, ratio: (off * scales[q]!) / scales[p]! });
      scales[p] = scales[p]! / diagonal;
    }
    knots.splice(mu + 1, 0, t);
    if (atAlpha) deadLeft++;
  }
  return { start, rows: replay(steps, scales), steps, scales };
}

/** μ with knots[μ] ≤ t < knots[μ + 1]. */
function lastKnotAtMost(knots: readonly number[], t: number): number {
  let mu = 0;
  while (mu + 1 < knots.length && knots[mu + 1]! <= t) mu++;
  return mu;
}

/** The rows of C: the steps replayed on the identity, then scaled. */
function replay(steps: readonly Step[], scales: Float64Array): Float64Array[] {
  const rows = Array.from({ length: scales.length }, (_, r) => Float64Array.from(scales, (_, c) => (c === r ? 1 : 0)));
  for (const { target, source, ratio } of steps) {
    const row = rows[target]!;
    rows[source]!.forEach((v, c) => (row[c]! -= ratio * v));
  }
  rows.forEach((row, r) => row.forEach((v, c) => (row[c] = v * scales[r]!)));
  return rows;
}
