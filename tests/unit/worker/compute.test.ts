import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { limitPoints, type Mask, maskInfo, openCurveEPI, refinableValues, subdivideOnce } from '../../../src/core/index';
import { makeMask } from '../../../src/schemes/index';
import { computeFrame } from '../../../src/worker/compute';
import type { FrameRequest, FrameResult } from '../../../src/worker/protocol';
import { createSchemeCache } from '../../../src/worker/schemeCache';
import { arbitraryRequest, chaikin, expectClose, frame, requestOf, schemes } from './computeFixtures';
import { frameRequest } from './fixtures';

/** A request's frame as computeFrame gives it, beside the request's mask. */
function computed(request: FrameRequest): { readonly result: FrameResult; readonly mask: Mask } {
  return { result: frame(computeFrame(request)), mask: makeMask(request.scheme) };
}

/** Each polygon is one subdivision step (20) of the one before it, the first one of `start`. */
function expectSubdivisionChain(start: Float64Array, polygons: readonly Float64Array[], mask: Mask, closed: boolean): void {
  let previous = start;
  for (const polygon of polygons) {
    expectClose(polygon, subdivideOnce(previous, mask, { closed }), 0);
    previous = polygon;
  }
}

describe('computeFrame', () => {
  const requests = arbitraryRequest.map(requestOf);

  it('computeFrame(request).curve equals limitPoints(points, mask, level) for free ends', () => {
    fc.assert(
      fc.property(requests, (request) => {
        const { result, mask } = computed(request);
        expectClose(result.curve, limitPoints(request.points, mask, request.level, { closed: request.closed }), 1e-11);
        expect(result.level).toBe(request.level);
        expect(result).not.toHaveProperty('capped');
      }),
      { numRuns: 60 },
    );
  });

  it('returns the level-1 … levels polygons asked for, each one subdivision step (20) of the one before', () => {
    fc.assert(
      fc.property(requests, (request) => {
        const { result, mask } = computed(request);
        expect(result.levels).toHaveLength(request.levels);
        expectSubdivisionChain(request.points, result.levels, mask, request.closed);
      }),
      { numRuns: 40 },
    );
  });

  it("a closed Chaikin polygon's level 1 is the corner cutting P'_2q = ¾P_(q−1) + ¼P_q, P'_2q+1 = ¼P_(q−1) + ¾P_q", () => {
    const P = [
      [0, 0],
      [4, 0],
      [4, 8],
    ] as const;
    const expected: number[] = [];
    for (let q = 0; q < 3; q++) {
      const before = P[(q + 2) % 3]!;
      const here = P[q]!;
      expected.push(0.75 * before[0] + 0.25 * here[0], 0.75 * before[1] + 0.25 * here[1]);
      expected.push(0.25 * before[0] + 0.75 * here[0], 0.25 * before[1] + 0.75 * here[1]);
    }
    const result = frame(computeFrame(frameRequest(1, { points: new Float64Array(P.flat()), levels: 1 })));
    expect(Array.from(result.levels[0]!)).toEqual(expected);
  });

  it('reports the mask, its maskInfo and φ at the φ level, as the core computes them', () => {
    const result = frame(computeFrame(frameRequest(3, { phiLevel: 4 })));
    const mask = makeMask(chaikin);
    expect(result.id).toBe(3);
    expect(Array.from(result.mask)).toEqual([0.25, 0.75, 0.75, 0.25]);
    expect(result.dilation).toBe(2);
    expect(result.info).toEqual(maskInfo(mask));
    const phi = refinableValues(mask, 4);
    expect(result.phi.x).toEqual(phi.x);
    expect(result.phi.y).toEqual(phi.y);
    // Chaikin's φ is the quadratic B-spline: φ(1) = φ(2) = 1/2, φ(3/2) = 3/4.
    expect(result.phi.y[16]).toBeCloseTo(0.5, 14);
    expect(result.phi.y[24]).toBeCloseTo(0.75, 14);
    expect(result.computeMs).toBeGreaterThanOrEqual(0);
    expect(result.schemeMs).toBeGreaterThanOrEqual(0);
    expect(result.schemeMs).toBeLessThanOrEqual(result.computeMs);
  });

  it('leaves the request unchanged', () => {
    const request = frameRequest(1, { levels: 2 });
    const before = Array.from(request.points);
    computeFrame(request);
    expect(Array.from(request.points)).toEqual(before);
  });
});

describe('computeFrame with a cache', () => {
  it('gives the same frame as without a cache, drag after drag, holding one scheme', () => {
    const cache = createSchemeCache();
    for (let step = 0; step < 5; step++) {
      const request = frameRequest(step, { points: new Float64Array([step, 0, 1, 0, 1, 1, 0, 1]), levels: 2 });
      const cached = frame(computeFrame(request, cache));
      const fresh = frame(computeFrame(request));
      expect({ ...cached, computeMs: 0, schemeMs: 0 }).toEqual({ ...fresh, computeMs: 0, schemeMs: 0 });
    }
    expect(cache.size).toBe(1);
  });

  it('keeps its own arrays when a frame is transferred away', () => {
    const cache = createSchemeCache();
    const first = frame(computeFrame(frameRequest(1), cache));
    const kept = { mask: Array.from(first.mask), phi: Array.from(first.phi.y), remainder: Array.from(first.info.remainder) };
    const buffers = [first.mask.buffer, first.phi.x.buffer, first.phi.y.buffer, first.info.remainder.buffer] as ArrayBuffer[];
    structuredClone(first, { transfer: buffers });
    expect(first.mask.length).toBe(0);
    const second = frame(computeFrame(frameRequest(2), cache));
    expect(Array.from(second.mask)).toEqual(kept.mask);
    expect(Array.from(second.phi.y)).toEqual(kept.phi);
    expect(Array.from(second.info.remainder)).toEqual(kept.remainder);
  });

  it("keeps a scheme's mask analysis after its φ has left the cache, and gives it again unchanged", () => {
    const cache = createSchemeCache(1);
    const pitolli = (h: number) => ({ family: 'pitolli', h, N: 2, M: 3 }) as const;
    const first = cache.get(pitolli(0.5), 4).info;
    cache.get(pitolli(0.505), 4);
    expect(cache.size).toBe(1);
    const again = cache.get(pitolli(0.5), 4);
    // The same object: not computed a second time; and the analysis of that mask.
    expect(again.info).toBe(first);
    expect({ ...again.info, remainder: Array.from(again.info.remainder) }).toEqual({ ...maskInfo(makeMask(pitolli(0.5))), remainder: Array.from(first.remainder) });
    // At another φ level the mask is the same: so is its analysis.
    expect(cache.get(pitolli(0.5), 5).info).toBe(first);
  });

  it('analyses a mask ahead, once, and gives that analysis with its φ', () => {
    const cache = createSchemeCache(1);
    const scheme = { family: 'pitolli', h: 0.5, N: 2, M: 3 } as const;
    expect(cache.analyse(scheme)).toBe(true);
    expect(cache.size).toBe(0);
    expect(cache.analyse(scheme)).toBe(false);
    const data = cache.get(scheme, 4);
    expect(cache.get(scheme, 5).info).toBe(data.info);
    expect({ ...data.info, remainder: Array.from(data.info.remainder) }).toEqual({ ...maskInfo(makeMask(scheme)), remainder: Array.from(data.info.remainder) });
    expect(cache.analyse({ ...scheme, h: 0.25 })).toBe(true);
  });

  it('computes a new entry when a parameter or the φ level changes', () => {
    const cache = createSchemeCache();
    computeFrame(frameRequest(1), cache);
    const other = frame(computeFrame(frameRequest(2, { scheme: { family: 'bspline', N: 3, M: 2 } }), cache));
    const finer = frame(computeFrame(frameRequest(3, { phiLevel: 5 }), cache));
    expect(cache.size).toBe(3);
    expect(Array.from(other.mask)).toEqual([1 / 8, 4 / 8, 6 / 8, 4 / 8, 1 / 8]);
    expect(finer.phi.x.length).toBe(3 * 2 ** 5 + 1);
  });
});

describe('computeFrame for open curves that interpolate their ends', () => {
  const interpolating = fc.record({
    scheme: fc.constantFrom(...schemes),
    level: fc.integer({ min: 0, max: 4 }),
    extra: fc.integer({ min: 0, max: 4 }),
    levels: fc.integer({ min: 0, max: 4 }),
    coordinates: fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 32, maxLength: 32 }),
  });

  const requests = interpolating.map((r): FrameRequest => ({ ...requestOf({ ...r, closed: false }), ends: 'interpolate' }));

  it('curve equals openCurveEPI(points, mask, level), from P_0 to P_(n−1)', () => {
    fc.assert(
      fc.property(requests, (request) => {
        const { result, mask } = computed(request);
        expectClose(result.curve, openCurveEPI(request.points, mask, request.level), 1e-10);
        const p = request.points;
        const c = result.curve;
        expect(Math.abs(c[0]! - p[0]!) + Math.abs(c[1]! - p[1]!)).toBeLessThan(1e-10);
        expect(Math.abs(c[c.length - 2]! - p[p.length - 2]!) + Math.abs(c[c.length - 1]! - p[p.length - 1]!)).toBeLessThan(1e-10);
      }),
      { numRuns: 40 },
    );
  });

  it('its level polygons are a subdivision chain (20) whose limit contains the curve', () => {
    fc.assert(
      fc.property(requests, (given) => {
        // As the planner asks: no more polygons than the curve level (the limit comparison below needs level ≥ k).
        const request = { ...given, levels: Math.min(given.levels, given.level) };
        const { result, mask } = computed(request);
        const k = request.levels;
        expect(result.levels).toHaveLength(k);
        if (k === 0) return;
        const [first, ...finer] = result.levels;
        expectSubdivisionChain(first!, finer, mask, false);
        // The level-k polygon's own curve covers more parameter range; the curve starts (L−1)(M^k − 1) level-k spans in.
        const M = mask.dilation;
        const L = (mask.coefficients.length - 1) / (M - 1);
        const whole = limitPoints(result.levels[k - 1]!, mask, request.level - k, { closed: false });
        const offset = 2 * (L - 1) * (M ** k - 1) * M ** (request.level - k);
        expectClose(result.curve, whole.subarray(offset, offset + result.curve.length), 1e-10);
      }),
      { numRuns: 40 },
    );
  });

  it('falls back to free ends where no blending B-basis exists (a_0 = 0 at h = 0), and says why in endsFallback', () => {
    const request: FrameRequest = { ...requestOf({ scheme: { family: 'pitolli', h: 0, N: 2, M: 2 }, closed: false, level: 3, levels: 0, extra: 2, coordinates: Array.from({ length: 32 }, (_, i) => i % 7) }), ends: 'interpolate' };
    const result = frame(computeFrame(request));
    expect(result.endsFallback).toMatch(/\S/);
    expect(result.endsFallback).not.toMatch(/\.$/);
    expect(result.warning).toBe(`Interpolated ends are not available here (${result.endsFallback}); drawing free ends.`);
    expectClose(result.curve, limitPoints(request.points, makeMask(request.scheme), 3, { closed: false }), 0);
    expect(frame(computeFrame({ ...request, ends: 'free' })).endsFallback).toBeUndefined();
  });
});
