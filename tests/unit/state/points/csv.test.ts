import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { formatPointsCsv, parsePointsCsv } from '../../../../src/state/points/csv';
import type { Point } from '../../../../src/state/types';

const coordinate = fc.double({ min: -1e6, max: 1e6, noNaN: true, noDefaultInfinity: true }).map((x) => x + 0);
const points = fc.array(fc.tuple(coordinate, coordinate), { minLength: 1, maxLength: 60 });

const ok = (text: string): readonly Point[] => {
  const result = parsePointsCsv(text);
  if (!result.ok) throw new Error(result.error);
  return result.points;
};
const error = (text: string): string => {
  const result = parsePointsCsv(text);
  if (result.ok) throw new Error(`accepted ${JSON.stringify(result.points)}`);
  return result.error;
};

describe('parsePointsCsv', () => {
  it('reads back exactly what formatPointsCsv writes', () => {
    fc.assert(
      fc.property(points, (list) => {
        expect(ok(formatPointsCsv(list))).toEqual(list);
      }),
    );
  });

  it('reads tab-separated cells as a spreadsheet copies them, with CRLF line ends and a trailing empty cell', () => {
    fc.assert(
      fc.property(points, (list) => {
        const text = list.map(([x, y]) => `${x}\t${y}\t`).join('\r\n');
        expect(ok(text)).toEqual(list);
      }),
    );
  });

  it('skips blank lines and a first line naming the columns', () => {
    expect(ok('x,y\n0,0\n\n  1 , 0.5 \n\n')).toEqual([[0, 0], [1, 0.5]]);
    expect(ok('"X"\t"Y"\n2\t3')).toEqual([[2, 3]]);
  });

  it('reads decimal commas between tabs or semicolons, and spaces as separators', () => {
    expect(ok('0,5\t1,25\n-2;3,5\n4 5')).toEqual([[0.5, 1.25], [-2, 3.5], [4, 5]]);
  });

  it('names the first bad line, counting blank lines, wherever it is', () => {
    fc.assert(
      fc.property(points, fc.nat(), fc.constantFrom('abc', '1,2,3', '7', '1,x', 'NaN,1', '1,Infinity', '2e6,0'), (list, at, bad) => {
        const lines = list.map(([x, y]) => `${x},${y}`);
        const k = at % (lines.length + 1);
        lines.splice(k, 0, bad);
        expect(error(lines.join('\n'))).toMatch(new RegExp(`^Line ${k + 1}: .*Nothing was changed\\.$`));
      }),
    );
  });

  it('says what is wrong with a line', () => {
    expect(error('0,0\n1,0\nabc')).toBe("Line 3: 'abc' has one value; write one point per line as x,y or x<Tab>y. Nothing was changed.");
    expect(error('0,0\n1,2,3')).toContain("'1,2,3' has 3 values");
    expect(error('0,zero')).toContain("y = 'zero' is not a number");
    expect(error('1e7,0')).toContain('|x| must be at most 1e6');
    expect(error('\n\n')).toMatch(/^No points were found/);
  });

  it('refuses more than 5000 points, naming the line of the first too many', () => {
    const text = Array.from({ length: 5001 }, (_, i) => `${i},0`).join('\n');
    expect(error(text)).toMatch(/^Line 5001: a design can have at most 5000 points/);
  });

  it('never throws: any text gives points or a message', () => {
    fc.assert(
      fc.property(fc.string({ unit: 'binary', maxLength: 200 }), (text) => {
        const result = parsePointsCsv(text);
        if (result.ok) expect(result.points.every(([x, y]) => Number.isFinite(x) && Number.isFinite(y))).toBe(true);
        else expect(result.error.length).toBeGreaterThan(0);
      }),
      { numRuns: 2000 },
    );
  });
});
