import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { scriptPieces } from '../../../../src/ui/format/scripts';

describe('scriptPieces(text)', () => {
  it('splits braced and single-character sub- and superscripts from the base text', () => {
    expect(scriptPieces('Φ^B_{3,4} on [0, 4]')).toEqual([
      { text: 'Φ', position: 'base' },
      { text: 'B', position: 'sup' },
      { text: '3,4', position: 'sub' },
      { text: ' on [0, 4]', position: 'base' },
    ]);
    expect(scriptPieces('a_k and γ_{h,2,3}')).toEqual([
      { text: 'a', position: 'base' },
      { text: 'k', position: 'sub' },
      { text: ' and γ', position: 'base' },
      { text: 'h,2,3', position: 'sub' },
    ]);
  });

  it('returns text without marks as one base piece', () => {
    expect(scriptPieces('The quadratic B-spline curve.')).toEqual([{ text: 'The quadratic B-spline curve.', position: 'base' }]);
  });

  it('keeps every character that is not a mark, in order', () => {
    fc.assert(
      fc.property(fc.string(), (text) => {
        const kept = scriptPieces(text).map((piece) => piece.text).join('');
        const unmarked = text.replace(/([_^])(\{([^{}]*)\}|([^\s{}]))/g, (_, _mark, _all, braced, single) => braced ?? single);
        expect(kept).toBe(unmarked);
      }),
    );
  });
});
