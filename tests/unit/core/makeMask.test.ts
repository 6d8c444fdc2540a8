import { describe, expect, it } from 'vitest';
import { makeMask, type Mask } from '../../../src/core/index';

const chaikin = (): Mask => ({ coefficients: new Float64Array([0.25, 0.75, 0.75, 0.25]), dilation: 2 });

describe('makeMask(key, build)', () => {
  it('builds a mask once per key and hands back the same object after', () => {
    let builds = 0;
    const build = () => {
      builds++;
      return chaikin();
    };
    const first = makeMask('test chaikin once', build);
    expect(makeMask('test chaikin once', build)).toBe(first);
    expect(builds).toBe(1);
    expect(Array.from(first.coefficients)).toEqual([0.25, 0.75, 0.75, 0.25]);
  });

  it('keeps different keys apart', () => {
    const a = makeMask('test key a', chaikin);
    const b = makeMask('test key b', chaikin);
    expect(a).not.toBe(b);
  });

  it('caches nothing when the builder throws, so the next call builds again', () => {
    let calls = 0;
    const failing = () => {
      calls++;
      throw new RangeError('no mask');
    };
    expect(() => makeMask('test failing', failing)).toThrow('no mask');
    expect(() => makeMask('test failing', failing)).toThrow('no mask');
    expect(calls).toBe(2);
  });

  it('forgets the least recently used key once 64 others have been asked for', () => {
    let builds = 0;
    const build = () => {
      builds++;
      return chaikin();
    };
    makeMask('test oldest', build);
    for (let i = 0; i < 64; i++) makeMask(`test filler ${i}`, chaikin);
    makeMask('test oldest', build);
    expect(builds).toBe(2);
  });
});
