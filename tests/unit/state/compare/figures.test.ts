import { describe, expect, it } from 'vitest';
import { figureSides, sideCaptions } from '../../../../src/state/compare/figures';
import { validateDesign } from '../../../../src/state/design';
import { FIGURES, figureById } from '../../../../src/state/figures';
import { PITOLLI_FIGURES } from '../../../../src/state/figures/pitolli';

const LEFT_RIGHT = ['pitolli-3', 'pitolli-6', 'pitolli-7'];

describe('left/right figures side by side', () => {
  it('are exactly Pitolli Figs. 3, 6 and 7: two parts named left and right on one polygon', () => {
    expect(FIGURES.filter((figure) => figureSides(figure) !== null).map((figure) => figure.id)).toEqual(LEFT_RIGHT);
  });

  it('open their left part with the right part’s scheme beside it, on the paper’s polygon', () => {
    for (const id of LEFT_RIGHT) {
      const paper = PITOLLI_FIGURES.find((figure) => figure.id === id)!;
      const opened = figureById(id)!;
      const [left, right] = opened.parts;
      expect(left!.design).toEqual({ ...paper.parts[0]!.design, compare: paper.parts[1]!.design.scheme });
      // The right part alone still opens in one editor, and its overlays and panels are the paper's.
      expect(right).toBe(paper.parts[1]);
      expect(left!.overlays).toBe(paper.parts[0]!.overlays);
      const checked = validateDesign(left!.design);
      expect(checked.ok && checked.design).toEqual(left!.design);
    }
    expect(figureById('pitolli-6')!.parts[0]!.design.compare).toEqual({ family: 'pitolli', h: 0.75, N: 2, M: 3 });
    expect(figureById('pitolli-3')!.parts[0]!.design.compare).toEqual({ family: 'bspline', N: 2, M: 3 });
  });

  it('leave every other figure as the paper has it, in one editor', () => {
    for (const figure of FIGURES.filter((f) => !LEFT_RIGHT.includes(f.id))) {
      for (const part of figure.parts) expect(part.design.compare).toBeUndefined();
    }
  });

  it('give each side its caption only while both sides are shown', () => {
    const six = figureById('pitolli-6')!;
    const both = six.parts[0]!.design;
    expect(sideCaptions(six, 0, both)?.left).toMatch(/^The C⁰-curves γ_\{h,2,2\}/);
    expect(sideCaptions(six, 0, both)?.right).toMatch(/^The C¹-curves γ_\{h,2,3\}/);
    expect(sideCaptions(six, 1, six.parts[1]!.design)).toBeNull();
    expect(sideCaptions(six, 0, { ...both, compare: undefined })).toBeNull();
    expect(sideCaptions(figureById('pitolli-4'), 0, both)).toBeNull();
    expect(sideCaptions(null, 0, both)).toBeNull();
  });
});
