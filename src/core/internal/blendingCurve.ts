import { freeCurve } from './freeCurve';
import { supportLength } from './maskShape';
import type { BBasisBlock, BBasisBlocks, CheckedMask, Points } from './types';

/**
 * The curve Σ P_i b_i at x = g/M^level, g = 0 … β·M^level (β = n − L + 1), for the blending B-basis b = C·u
 * on [0, β] whose blocks are given. Away from the ends b_i = u_i, and the curve is the free one of limitPoints.
 * Near them each b_i is found from exact φ samples by replaying the elimination on values (BBasisBlock),
 * never from C, whose entries near m! would cancel away the digits of the end points. `phi` is φ at x = g/M^level
 * (refinableValues(mask, level).y): the caller computes it, above the floor.
 */
export function blendingCurve(points: Points, mask: CheckedMask, blocks: BBasisBlocks, level: number, phi: Float64Array): Float64Array {
  const { n } = blocks;
  const L = supportLength(mask);
  const grow = mask.dilation ** level;
  const beta = n - L + 1;
  const curve = freeCurve(points, mask, level);
  // u_i(g/M^level) = φ(g/M^level + L − 1 − i).
  const u = (i: number, g: number): number => phi[(L - 1 - i) * grow + g] ?? 0;
  const values = blocks.blocks.map((block) => new Float64Array(block.rows.length));
  const modified = new Uint8Array(n);
  for (const { start, rows } of blocks.blocks) modified.fill(1, start, start + rows.length);
  for (const g of endGrid(blocks, L, beta, grow)) {
    let x = 0;
    let y = 0;
    let sum = 0;
    blocks.blocks.forEach((block, b) => {
      const v = blockValues(block, values[b]!, (i) => u(i, g));
      for (let r = 0; r < v.length; r++) {
        sum += v[r]!;
        x += v[r]! * points[2 * (block.start + r)]!;
        y += v[r]! * points[2 * (block.start + r) + 1]!;
      }
    });
    const first = Math.max(0, Math.floor(g / grow) - 1);
    const last = Math.min(n - 1, Math.floor(g / grow) + L - 1);
    for (let i = first; i <= last; i++) {
      if (modified[i]) continue;
      const w = u(i, g);
      sum += w;
      x += w * points[2 * i]!;
      y += w * points[2 * i + 1]!;
    }
    // Σ b_i = 1 (§3); the scales d of Cᵀd = 1 carry C's conditioning (entries up to 1e12 at L = 13) into that sum.
    curve[2 * g] = x / sum;
    curve[2 * g + 1] = y / sum;
  }
  // b_i(0) = δ_i0 and b_i(β) = δ_i(n−1) (§3): the first elimination pass makes f_i vanish at the end, and the
  // rounding it leaves there the scales (up to about m!) would multiply. The end points are the theory's.
  curve.set(points.subarray(0, 2), 0);
  curve.set(points.subarray(2 * n - 2), curve.length - 2);
  return curve;
}

/** b_(start+r) at one x for r = 0 … rows − 1, from u at that x: the block's steps replayed, then its scales. */
export function blockValues(block: BBasisBlock, out: Float64Array, u: (i: number) => number): Float64Array {
  for (let r = 0; r < out.length; r++) out[r] = u(block.start + r);
  for (const { target, source, ratio } of block.steps) out[target]! -= ratio * out[source]!;
  for (let r = 0; r < out.length; r++) out[r]! *= block.scales[r]!;
  return out;
}

/** The grid indices g where some modified b_i is non-zero: within the supports of the blocks' rows, in [0, β]. */
function* endGrid(blocks: BBasisBlocks, L: number, beta: number, grow: number): Generator<number> {
  let next = 0;
  for (const { start, rows } of blocks.blocks) {
    const from = Math.max(next, Math.max(0, start - L + 1) * grow);
    const to = Math.min(beta, start + rows.length) * grow;
    for (let g = from; g <= to; g++) yield g;
    next = Math.max(next, to + 1);
  }
}
