import { describe, expect, it } from 'vitest';
import { maskInfo } from '../../../../src/core/index';
import { makeMask, type Scheme } from '../../../../src/schemes/index';
import { PRESETS } from '../../../../src/state/teach/analysis';
import { operator } from '../../../../src/worker/jobs/operator';
import { countText, curveVerdict, operatorVerdict, type CurveCheck } from '../../../../src/ui/format/verdict';
import { curveShape } from '../../../../src/ui/teach/curveShape';
import { curvePoints } from '../../../../src/core/index';

const info = (scheme: Scheme) => maskInfo(makeMask(scheme));
const pitolli = (h: number, N: number, M: number): Scheme => ({ family: 'pitolli', h, N, M });

/** S f of a preset for one scheme, as Function mode computes it, and its check. */
function checked(scheme: Scheme, preset: keyof typeof PRESETS) {
  const { curves } = operator({ schemes: [scheme], expression: PRESETS[preset].expression, interval: PRESETS[preset].interval });
  const { monotone, convex } = curves[0]!.shape;
  return { f: `f = ${PRESETS[preset].label()}`, monotone, convex };
}

const SQUARE = [[0, 0], [1, 0], [1, 1], [0, 1]] as const;

/** The curve check of the closed square at level 5, as the Properties panel makes it. */
function squareCheck(scheme: Scheme): CurveCheck {
  const curve = curvePoints(Float64Array.from(SQUARE.flat()), makeMask(scheme), 5, { closed: true });
  return curveShape(SQUARE, curve, true);
}

describe('operatorVerdict', () => {
  it('says "proven" and names the theorem only where φ is proven totally positive and reproduces x', () => {
    const verdict = operatorVerdict(info(pitolli(0.5, 2, 3)), null);
    expect(verdict.outcome).toBe('proven');
    expect(verdict.text).toMatch(/^proven: 0 ≤ h = 0\.5 ≤ 1: the first paper proves φ totally positive .* \(Pitolli §1, \(5\)–\(6\) and \(28\)\)/);
  });

  it('at h = −0.5, N = 2, M = 3 is not "yes": the monotone ramp loses monotonicity, and it says where', () => {
    const scheme = pitolli(-0.5, 2, 3);
    expect(operatorVerdict(info(scheme), null)).toMatchObject({ outcome: 'not-proven' });
    const verdict = operatorVerdict(info(scheme), checked(scheme, 'ramp'));
    expect(verdict.outcome).toBe('lost');
    expect(verdict.text).toMatch(/^lost here: S f loses the monotonicity of the samples of f = monotone ramp near \[/);
    expect(verdict.text).toMatch(/total positivity is not proven \(h = −0\.5 is outside \[0, 1\]/);
    expect(verdict.text).not.toMatch(/yes|keeps monotonicity and convexity/);
  });

  it('Fig. 7 left (h = 0.5, N = 2, M = 2): convexity lost, with no count that is only the grid’s', () => {
    const scheme = pitolli(0.5, 2, 2);
    const check = checked(scheme, 'paper10');
    const verdict = operatorVerdict(info(scheme), check);
    expect(verdict.outcome).toBe('lost');
    expect(verdict.text).toMatch(/loses the convexity .* at more places on every finer grid/);
    expect(countText(check.convex)).toBe('more on every finer grid');
    expect(verdict.text).toMatch(/r = 1 < 2 factors/);
  });

  it('"kept here" when a scheme outside the theorems keeps the shape of this f, and says no theorem covers every f', () => {
    // h = 1.5 with N = 4, M = 2 is GPP (4, 3.415…), proven; h = 2, N = 3, M = 3 is outside every proven range.
    const scheme = pitolli(2, 3, 3);
    const verdict = operatorVerdict(info(scheme), checked(scheme, 'ramp'));
    expect(verdict.outcome).toBe('kept');
    expect(verdict.text).toMatch(/^kept here for f = monotone ramp: .* no theorem covers every f/);
  });
});

describe('curveVerdict', () => {
  it('at h = −0.5, N = 2, M = 3 the square’s curve is not convex: "lost here", with the stretches marked', () => {
    const scheme = pitolli(-0.5, 2, 3);
    const check = squareCheck(scheme);
    expect([check.polygonConvex, check.curveConvex]).toEqual([true, false]);
    const verdict = curveVerdict(info(scheme), check);
    expect(verdict.outcome).toBe('lost');
    expect(verdict.text).toMatch(/^lost here: the polygon is convex but the curve is not: it turns the other way along \d+ stretch/);
  });

  it('is proven for a totally positive continuous φ, and the square’s curve is then convex', () => {
    const scheme = pitolli(0.5, 2, 3);
    expect(curveVerdict(info(scheme), squareCheck(scheme)).outcome).toBe('proven');
    expect(squareCheck(scheme).curveConvex).toBe(true);
  });

  it('says "not proven" for the box, whose limit is not a curve, and for a polygon that is not convex', () => {
    expect(curveVerdict(info(pitolli(0, 2, 2)), null).text).toMatch(/^not proven: φ is not continuous/);
    const scheme = pitolli(-0.5, 2, 3);
    const notConvex: CurveCheck = { closed: true, polygonConvex: false, curveConvex: false, against: 0 };
    expect(curveVerdict(info(scheme), notConvex).text).toMatch(/^not proven: .*this polygon is not convex, so it does not test it/);
  });
});
