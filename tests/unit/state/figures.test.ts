import { describe, expect, it } from 'vitest';
import { makeMask } from '../../../src/schemes/index';
import { validateDesign } from '../../../src/state/design';
import { FIGURES, figureById, figureFromKey, figureKey } from '../../../src/state/figures';
import { figureTeachActions } from '../../../src/state/figures/actions';
import { sweepOverlays } from '../../../src/state/figures/sweep';
import { initialState } from '../../../src/state/defaults';
import { reduce } from '../../../src/state/reducer';

describe('figures', () => {
  it('has the nine figures of the two papers with unique ids and non-empty captions', () => {
    expect(FIGURES.map((f) => f.id)).toEqual(['pitolli-1', 'pitolli-2', 'pitolli-3', 'pitolli-4', 'pitolli-5', 'pitolli-6', 'pitolli-7', 'gpp-1', 'gpp-2']);
    expect(new Set(FIGURES.map((f) => f.id)).size).toBe(FIGURES.length);
    for (const figure of FIGURES) {
      expect(figure.caption.length).toBeGreaterThan(40);
      expect(figure.title.length).toBeGreaterThan(0);
      expect(new Set(figure.parts.map((p) => p.name)).size).toBe(figure.parts.length);
    }
  });

  it('every figure design passes validateDesign and every overlay and analysis scheme passes makeMask', () => {
    for (const figure of FIGURES) {
      for (const part of figure.parts) {
        const checked = validateDesign(part.design);
        expect(checked.ok, `${figure.id}/${part.name}: ${checked.ok ? '' : checked.error}`).toBe(true);
        for (const overlay of part.overlays) expect(() => makeMask(overlay.scheme)).not.toThrow();
        for (const scheme of part.analysis.operator?.schemes ?? []) expect(() => makeMask(scheme)).not.toThrow();
        expect(part.analysis.operator?.styles.length ?? 0).toBe(part.analysis.operator?.schemes.length ?? 0);
      }
    }
  });

  it('Fig. 4 draws h = 0.75, 0.5, 0.25 solid, dashed, dotted and the B-spline b₂,₂ thin, as its caption says', () => {
    const [part] = figureById('pitolli-4')!.parts;
    expect(part!.overlays.map((o) => [o.scheme, o.style, o.weight])).toEqual([
      [{ family: 'pitolli', h: 0.75, N: 2, M: 2 }, 'solid', 'normal'],
      [{ family: 'pitolli', h: 0.5, N: 2, M: 2 }, 'dashed', 'normal'],
      [{ family: 'pitolli', h: 0.25, N: 2, M: 2 }, 'dotted', 'normal'],
      [{ family: 'bspline', N: 2, M: 2 }, 'solid', 'thin'],
    ]);
  });

  it('figureKey and figureFromKey round-trip every part, and unknown keys give null', () => {
    for (const figure of FIGURES) {
      figure.parts.forEach((_, part) => expect(figureFromKey(figureKey(figure.id, part))).toEqual({ figure, part }));
    }
    expect(figureKey('pitolli-6', 1)).toBe('pitolli-6/right');
    expect(figureFromKey('pitolli-9')).toBeNull();
    expect(figureFromKey('pitolli-6/middle')).toBeNull();
  });

  it('opening a figure is one undo entry, shows its caption and overlays, and undo restores the previous design', () => {
    const start = initialState();
    const figure = figureById('pitolli-7')!;
    const state = reduce(start, { type: 'figures/open', figure: figure.id, part: 0 });
    expect(state.design.scheme).toEqual({ family: 'pitolli', h: 0.5, N: 2, M: 2 });
    expect(state.history.past).toHaveLength(1);
    expect(state.teach.lessons.figure).toBe('pitolli-7');
    expect(state.teach.lessons.part).toBe(0);
    expect(state.teach.lessons.overlays.map((o) => o.style)).toEqual(['dashed']);
    expect(state.teach.analysis.functionMode).toBe(true);
    expect(state.teach.analysis.compare?.schemes).toEqual([{ family: 'pitolli', h: 0.5, N: 2, M: 2 }, { family: 'bspline', N: 2, M: 2 }]);
    const undone = reduce(state, { type: 'history/undo' });
    expect(undone.design).toEqual(start.design);
    expect(undone.teach.lessons.figure).toBeNull();
    expect(undone.teach.analysis.compare).toBeNull();
  });

  it('figureTeachActions asks the analysis panel for S f of (10) in Fig. 7 and for the B-basis on [0, 6] in GPP Fig. 2', () => {
    const types = (id: string) => figureTeachActions(figureById(id)!, 0);
    expect(types('pitolli-7')).toContainEqual({ type: 'analysis/setPreset', preset: 'paper10' });
    expect(types('pitolli-7')).toContainEqual({ type: 'analysis/setFunctionMode', on: true });
    expect(types('gpp-2')).toContainEqual({ type: 'analysis/setBBasis', on: true, alpha: 0, beta: 6 });
    expect(types('pitolli-2')).toContainEqual({ type: 'analysis/setFunctionMode', on: false });
    expect(() => figureTeachActions(figureById('pitolli-2')!, 1)).toThrow(RangeError);
  });

  it('sweepOverlays styles h in turn solid, dashed, dotted and draws the B-spline h thin; none for a B-spline', () => {
    const overlays = sweepOverlays({ family: 'pitolli', h: 0.5, N: 3, M: 2 }, [0.25, 1, 0.5, 0.75]);
    expect(overlays.map((o) => [o.style, o.weight, o.scheme])).toEqual([
      ['solid', 'normal', { family: 'pitolli', h: 0.25, N: 3, M: 2 }],
      ['solid', 'thin', { family: 'pitolli', h: 1, N: 3, M: 2 }],
      ['dashed', 'normal', { family: 'pitolli', h: 0.5, N: 3, M: 2 }],
      ['dotted', 'normal', { family: 'pitolli', h: 0.75, N: 3, M: 2 }],
    ]);
    expect(sweepOverlays({ family: 'bspline', N: 2, M: 2 }, [0.5])).toEqual([]);
  });
});
