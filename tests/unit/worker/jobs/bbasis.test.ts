import { describe, expect, it } from 'vitest';
import { makeMask } from '../../../../src/core/index';
import { bbasis, propositionA } from '../../../../src/worker/jobs/bbasis';

const bspline = (N: number) => ({ family: 'bspline', N, M: 2 }) as const;

describe('the B-basis panel\'s Proposition A check', () => {
  for (const N of [12, 15, 18, 25, 39]) {
    for (const beta of [4, 32, 60]) {
      it(`holds for the B-spline of degree ${N} on [0, ${beta}] (clamped B-spline basis), never "fails" from rounding`, () => {
        const { propositionA } = bbasis({ scheme: bspline(N), alpha: 0, beta });
        expect(propositionA).toMatchObject({ verdict: 'holds', holds: true, worst: null });
      });
    }
  }

  it('where the samples and end limits cannot settle a pair of a high-degree B-spline, the reason names the theorem and the pair', () => {
    const { propositionA } = bbasis({ scheme: bspline(39), alpha: 0, beta: 4 });
    expect(propositionA.reason).toMatch(/^Holds by the theorem: the basis is the clamped B-spline basis of degree 39/);
    expect(propositionA.reason).toMatch(/leave b\d+\/b\d+ open/);
  });

  it('for a low-degree B-spline and for Pitolli/GPP masks in their proven ranges every pair is settled numerically', () => {
    for (const scheme of [bspline(3), { family: 'pitolli', h: 0.5, N: 3, M: 2 }, { family: 'pitolli', h: 1.5, N: 4, M: 2 }, { family: 'gpp', m: 3, h: 4 }] as const) {
      const { propositionA } = bbasis({ scheme, alpha: 0, beta: 5 });
      expect(propositionA).toMatchObject({ verdict: 'holds', reason: 'Every pair is settled by the samples and the exact end limits.' });
    }
  });

  it('fails, and says why, for Pitolli N = 2, M = 2 with h = 3, outside the proven 0 < h < 2: a basis function is negative', () => {
    const out = bbasis({ scheme: { family: 'pitolli', h: 3, N: 2, M: 2 }, alpha: 0, beta: 5 });
    expect(out.minimum).toBeLessThan(-0.1);
    expect(out.propositionA.verdict).toBe('fails');
    expect(out.propositionA.holds).toBe(false);
    expect(out.propositionA.worst!.inf).toBeLessThan(0);
    expect(out.propositionA.reason).toMatch(/^Fails: b\d+ takes the value -[\d.]+ < 0 where b\d+ > 0/);
  });

  it('without a theorem, a pair that floating point cannot settle is reported undecided, with the reason, not as failing', () => {
    const out = bbasis({ scheme: bspline(39), alpha: 0, beta: 4 });
    const identity = out.shifted.map((_, i) => Float64Array.from(out.shifted, (_, j) => (i === j ? 1 : 0)));
    const check = propositionA(makeMask(bspline(39)), out.shifted, identity);
    expect(check).toMatchObject({ verdict: 'undecided', holds: false });
    expect(check.reason).toMatch(/^Undecided: .*no theorem covers this basis\.$/);
  });
});
