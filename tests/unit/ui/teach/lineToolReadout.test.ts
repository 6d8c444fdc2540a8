import { describe, expect, it } from 'vitest';
import { makeMask, maskInfo, type MaskSource } from '../../../../src/core/index';
import { crossingVerdict } from '../../../../src/ui/format/verdict';
import { crossingSentence } from '../../../../src/ui/teach/lineToolReadout';

const info = (scheme: MaskSource) => maskInfo(makeMask(scheme));
const pitolli = (h: number, M: number): MaskSource => ({ family: 'pitolli', h, N: 2, M });

describe('the Line tool’s sentence', () => {
  it('states variation diminishing as proven only inside the theorem’s range', () => {
    expect(crossingVerdict(info(pitolli(0.5, 3)), { polygon: 2, curve: 2 }).outcome).toBe('proven');
    const outside = info(pitolli(1.2, 3));
    expect(outside.totalPositivity.proven).toBe(false);
    const kept = crossingSentence({ polygon: 2, curve: 2 }, outside);
    expect(kept).toMatch(/kept here/i);
    expect(kept).toMatch(/not proven/);
    expect(kept).not.toMatch(/never crosses/);
    const lost = crossingSentence({ polygon: 2, curve: 4 }, outside);
    expect(lost).toMatch(/^The line crosses the control polygon 2 times and the curve 4 times\. Lost here/);
  });

  it('names the property and its theorem where it is proven', () => {
    const sentence = crossingSentence({ polygon: 1, curve: 1 }, info(pitolli(0.5, 2)));
    expect(sentence).toMatch(/Proven: .*never crosses a line more often than its polygon.*Pitolli §1/);
    expect(crossingSentence({ polygon: 1, curve: 3 }, info(pitolli(0.5, 2)))).toMatch(/Waiting for the curve/);
  });
});
