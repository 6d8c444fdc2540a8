import { describe, expect, it } from 'vitest';
import { frac, mathShape, mi, mn, mo, num, row, sub } from '../../../src/schemes/mathTree';

describe('mathShape', () => {
  it('names the tags without the texts', () => {
    expect(mathShape(row(sub(mi('a'), mi('k')), mo('='), frac(mn('1'), mn('4'))))).toBe('mrow(msub(mi,mi),mo,mfrac(mn,mn))');
  });

  it('is equal for two values of one sign and differs when a sign appears', () => {
    expect(mathShape(num(0.25))).toBe(mathShape(num(0.75)));
    expect(mathShape(num(-0.25))).not.toBe(mathShape(num(0.25)));
  });
});
