import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bsplineMask, gppMask, integerValues, pitolliMask, refinableValues, subdivideOnce } from '../../../../src/core/index';
import { sequenceLength, subdivisionStep } from '../../../../src/core/internal/step';
import { checkMask } from '../../../../src/core/support';
import type { CheckedMask, Mask } from '../../../../src/core/types';

// The fast paths (written-out steps for M = 2, 3, the in-place stencil with the grid in its pass) must
// give the very same doubles as the plain sums of (20), taken from t = 0 up and starting at 0.

/** One step of (20) straight from the definition: output Mq + r = Σ_t a_(r+Mt) P_(q−t). */
function referenceStep(data: Float64Array, dim: number, a: Float64Array, M: number, closed: boolean): Float64Array {
  const n = data.length / dim;
  const K = a.length - 1;
  const length = closed ? M * n : M * (n - 1) + K + 1;
  const out = new Float64Array(length * dim);
  for (let j = 0; j < length; j++) {
    const q = Math.floor(j / M);
    const r = j % M;
    for (let d = 0; d < dim; d++) {
      let sum = 0;
      for (let t = 0; r + M * t <= K; t++) {
        let k = q - t;
        if (closed) k = ((k % n) + n) % n;
        else if (k < 0 || k >= n) continue;
        sum += a[r + M * t]! * data[k * dim + d]!;
      }
      out[j * dim + d] = sum;
    }
  }
  return out;
}

function expectSameDoubles(actual: Float64Array, expected: Float64Array): void {
  expect(actual.length).toBe(expected.length);
  for (let i = 0; i < expected.length; i++) {
    if (!Object.is(actual[i], expected[i])) expect({ i, value: actual[i] }).toEqual({ i, value: expected[i] });
  }
}

const entry = fc.oneof(
  { weight: 20, arbitrary: fc.double({ min: -1e3, max: 1e3, noNaN: true }) },
  { weight: 1, arbitrary: fc.constantFrom(0, -0, Infinity, -Infinity, Number.NaN) },
);
const finiteEntry = fc.double({ min: -1e3, max: 1e3, noNaN: true });

const stepCase = fc.record({
  M: fc.integer({ min: 2, max: 4 }),
  taps: fc.integer({ min: 1, max: 16 }),
  dim: fc.integer({ min: 1, max: 3 }),
  n: fc.integer({ min: 1, max: 40 }),
  closed: fc.boolean(),
  reuse: fc.boolean(),
  finite: fc.boolean(),
}).chain((c) => fc.record({
  c: fc.constant(c),
  a: fc.array(finiteEntry, { minLength: c.taps, maxLength: c.taps }).map((v) => Float64Array.from(v)),
  data: fc.array(c.finite ? finiteEntry : entry, { minLength: c.n * c.dim, maxLength: c.n * c.dim }).map((v) => Float64Array.from(v)),
}));

describe('subdivisionStep(data, mask, { dim, closed, out }) on its fast paths', () => {
  it('gives bit for bit the plain sums of (20), closed and open, dim 1, 2 and 3, with and without a reused out', () => {
    fc.assert(
      fc.property(stepCase, ({ c, a, data }) => {
        // The step's own inputs, unchecked: any taps, as the fast paths meet them.
        const mask = { coefficients: a, dilation: c.M } as CheckedMask;
        const expected = referenceStep(data, c.dim, a, c.M, c.closed);
        const out = c.reuse ? new Float64Array(sequenceLength(c.n, mask, 1, c.closed) * c.dim).fill(7) : undefined;
        const result = subdivisionStep(data, mask, { dim: c.dim, closed: c.closed, out });
        if (out) expect(result).toBe(out);
        expectSameDoubles(result, expected);
      }),
      { numRuns: 400 },
    );
  });

  it('gives the plain sums on long polygons, where the written-out steps do nearly all the work', () => {
    for (const mask of [bsplineMask(2, 2), bsplineMask(2, 3), pitolliMask(0.5, 6, 3), bsplineMask(4, 2), pitolliMask(0.25, 5, 3), gppMask(5, 7, 1)].map((given) => checkMask(given))) {
      for (const n of [200, 201]) {
        const data = Float64Array.from({ length: 2 * n }, (_, i) => Math.sin(i * 0.7) * 100);
        for (const closed of [true, false]) {
          expectSameDoubles(subdivisionStep(data, mask, { dim: 2, closed }), referenceStep(data, 2, mask.coefficients, mask.dilation, closed));
          expectSameDoubles(subdivisionStep(data.subarray(0, n), mask, { dim: 1, closed }), referenceStep(data.subarray(0, n), 1, mask.coefficients, mask.dilation, closed));
        }
      }
    }
  });
});

describe('subdivideOnce(points, mask, { closed, out })', () => {
  it('writes into out and returns it, with the same values as a fresh result', () => {
    const points = Float64Array.from({ length: 40 }, (_, i) => (i * 37) % 11);
    for (const closed of [true, false]) {
      const mask = bsplineMask(2, 3);
      const out = new Float64Array(2 * sequenceLength(20, checkMask(mask), 1, closed));
      expect(subdivideOnce(points, mask, { closed, out })).toBe(out);
      expectSameDoubles(out, referenceStep(points, 2, mask.coefficients, 3, closed));
    }
  });

  it('rejects an out of the wrong length or sharing memory with the points, naming out', () => {
    const points = new Float64Array(8);
    expect(() => subdivideOnce(points, bsplineMask(2, 2), { closed: true, out: new Float64Array(15) })).toThrow(/out must have length 16/);
    const shared = new Float64Array(24);
    expect(() => subdivideOnce(shared.subarray(0, 8), bsplineMask(2, 2), { closed: true, out: shared.subarray(8, 24) })).toThrow(/out must not share memory/);
  });
});

/** φ(i / M^J) the plain way: the impulse through J reference steps, then Σ_u φ(u) s_(j−u) with s zero outside. */
function referencePhi(mask: Mask, level: number): Float64Array {
  let s: Float64Array = new Float64Array([1]);
  for (let j = 0; j < level; j++) s = referenceStep(s, 1, mask.coefficients, mask.dilation, false);
  const phi = integerValues(mask);
  const L = phi.length - 1;
  const count = L * mask.dilation ** level + 1;
  const y = new Float64Array(count);
  for (let j = 0; j < count; j++) {
    let sum = 0;
    for (let u = 0; u <= L; u++) if (j - u >= 0 && j - u < s.length) sum += phi[u]! * s[j - u]!;
    y[j] = sum;
  }
  return y;
}

describe('refinableValues(mask, level) on its fast path', () => {
  it('gives bit for bit the plain cascade and stencil, and x = i / M^level rounded once, fresh and into stale arrays', () => {
    const maskCase = fc.oneof(
      fc.record({ N: fc.integer({ min: 0, max: 7 }), M: fc.integer({ min: 2, max: 4 }) }).map(({ N, M }) => bsplineMask(N, M)),
      fc.record({ h: fc.constantFrom(0, 0.25, 0.5, 1, 1.5), N: fc.integer({ min: 2, max: 6 }), M: fc.constantFrom(2, 3) }).map(({ h, N, M }) => pitolliMask(h, N, M)),
    );
    fc.assert(
      fc.property(maskCase, fc.integer({ min: 0, max: 6 }), (mask, level) => {
        const { x, y } = refinableValues(mask, level);
        const expectedY = referencePhi(mask, level);
        const grid = mask.dilation ** level;
        const expectedX = Float64Array.from({ length: y.length }, (_, i) => i / grid);
        expectSameDoubles(y, expectedY);
        expectSameDoubles(x, expectedX);
        // Stale values everywhere: the stencil's pass and the grid below it must write every entry.
        const out = { x: new Float64Array(x.length).fill(Number.NaN), y: new Float64Array(y.length).fill(Number.NaN) };
        refinableValues(mask, level, { out });
        expectSameDoubles(out.y, expectedY);
        expectSameDoubles(out.x, expectedX);
      }),
      { numRuns: 150 },
    );
  });
});
