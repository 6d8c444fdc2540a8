import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { defaultDesign, initialState } from '../../../../src/state/defaults';
import { designsEqual } from '../../../../src/state/design';
import { figureById } from '../../../../src/state/figures';
import { formatLink, parseLink, stateLink } from '../../../../src/state/link/link';
import { linkOpening } from '../../../../src/state/link/open';
import { reduce } from '../../../../src/state/reducer';
import type { Action, AppState } from '../../../../src/state/types';
import { designArb } from '../arbitraries';
import { MAX_SWEEP } from '../../../../src/core/budgets';

const errorOf = (hash: string): string => {
  const result = parseLink(hash);
  return result.ok ? 'ok' : result.error;
};
const run = (state: AppState, actions: readonly Action[]): AppState => actions.reduce(reduce, state);
const figure = (id: string) => figureById(id)!;

describe('parseLink: figures', () => {
  it('opens fig=pitolli-1 alone as the figure’s own design', () => {
    const result = parseLink('#fig=pitolli-1');
    if (!result.ok) throw new Error(result.error);
    expect(result.design).toEqual(figure('pitolli-1').parts[0]!.design);
    expect(result.extras).toEqual({ fig: 'pitolli-1' });
  });

  it('takes a named part’s design, and the keys the link does hold on top of it', () => {
    const right = figure('pitolli-6').parts.find((part) => part.name === 'right')!;
    const result = parseLink('#fig=pitolli-6/right&level=3&pts=0,0;4,0;4,4');
    if (!result.ok) throw new Error(result.error);
    expect(result.design).toEqual({ ...right.design, level: 3, points: [[0, 0], [4, 0], [4, 4]] });
  });

  it('refuses an unknown figure without a family, and a scheme parameter without its family', () => {
    expect(errorOf('#fig=pitolli-999')).toMatch(/^fig: there is no figure 'pitolli-999' \(figures pitolli-1 … gpp-2\)/);
    expect(errorOf('#fig=pitolli-1&h=0.3')).toBe('h is given without family (expected family=bspline and all its parameters, or none of them)');
    expect(errorOf('#sweep=0.5')).toBe('family is missing (expected bspline, pitolli, gpp, fourpoint or custom)');
  });

  it('opens a design with an unknown figure, and says that the figure was left out', () => {
    const result = parseLink(`${formatLink(defaultDesign)}&fig=pitolli-999`);
    if (!result.ok) throw new Error(result.error);
    const opening = linkOpening(result, initialState(), { loadDesign: true });
    expect(opening.actions[0]).toEqual({ type: 'design/load', design: result.design });
    expect(opening.warnings).toEqual([expect.stringMatching(/^The link names the figure 'pitolli-999', which does not exist .*; its design was opened without it\.$/)]);
    expect(run(initialState(), opening.actions).teach.lessons.figure).toBeNull();
  });
});

describe('parseLink: numbers and points', () => {
  it('writes 1e21 without a + and reads it back, and reads a typed 1e+0 as 1', () => {
    const link = formatLink(defaultDesign, { sweep: [1e21, -1e-7, 0.5] });
    expect(link).toContain('&sweep=1e21,-1e-7,0.5');
    expect(link).not.toContain('+');
    const result = parseLink(link);
    expect(result.ok && result.extras.sweep).toEqual([1e21, -1e-7, 0.5]);
    const typed = parseLink('#family=pitolli&h=1e+0&N=2&M=3');
    expect(typed.ok && typed.design.scheme).toEqual({ family: 'pitolli', h: 1, N: 2, M: 3 });
  });

  it('refuses a design with fewer points than its scheme and closure need, naming pts and the range', () => {
    expect(errorOf('#family=pitolli&h=0.5&N=2&M=3&pts=0,0')).toBe('pts: a closed curve needs at least 2 control points (at most 5000), got 1');
    // The cubic B-spline's mask [1, 4, 6, 4, 1] / 8 has support [0, 4]: one whole span of an open curve takes 4 points.
    expect(errorOf('#family=bspline&N=3&M=2&closed=0&pts=0,0;1,0;2,0')).toBe('pts: an open curve with this scheme needs at least 4 control points (at most 5000), got 3');
    expect(errorOf('#family=bspline&N=3&M=2&closed=0&pts=0,0;1,0;2,0;3,0')).toBe('ok');
  });

  it('blames l, not h, for an l out of its range', () => {
    expect(errorOf('#family=gpp&m=4&h=5&l=1e308')).toBe('scheme: l must be a number from -2 to 6; 1e308 is too large');
  });

  it('round-trips every design with every extra, and never writes a + (property)', () => {
    const sweepArb = fc.option(fc.array(fc.double({ noNaN: true, noDefaultInfinity: true }), { minLength: 1, maxLength: MAX_SWEEP }), { nil: undefined });
    const figArb = fc.option(fc.constantFrom('pitolli-4', 'pitolli-6/right', 'gpp-1'), { nil: undefined });
    fc.assert(
      fc.property(designArb, figArb, sweepArb, (design, fig, sweep) => {
        const link = formatLink(design, { fig, sweep });
        expect(link).not.toContain('+');
        const result = parseLink(link);
        if (!result.ok) throw new Error(result.error);
        expect(designsEqual(result.design, design)).toBe(true);
        expect(result.extras).toEqual({ ...(fig === undefined ? {} : { fig }), ...(sweep === undefined ? {} : { sweep: sweep.map((h) => h + 0) }) });
      }),
      { numRuns: 300 },
    );
  });
});

describe('linkOpening', () => {
  it('opens the design and the figure together, and a later link without fig closes the figure', () => {
    const fig4 = figure('pitolli-4');
    const shown = run(initialState(), [{ type: 'figures/open', figure: fig4.id }]);
    const link = parseLink(stateLink(shown));
    if (!link.ok) throw new Error(link.error);
    const start = initialState({ ...defaultDesign, scheme: { family: 'bspline', N: 3, M: 2 } });
    const opened = run(start, linkOpening(link, start, { loadDesign: true }).actions);
    expect(opened.design).toEqual(fig4.parts[0]!.design);
    expect(opened.teach.lessons.figure).toBe('pitolli-4');
    expect(stateLink(opened)).toBe(stateLink(shown));
    expect(opened.history.past).toEqual([start.design]);

    const plain = parseLink(formatLink(defaultDesign));
    if (!plain.ok) throw new Error(plain.error);
    const closed = run(opened, linkOpening(plain, opened, { loadDesign: true }).actions);
    expect(closed.teach.lessons.figure).toBeNull();
    expect(closed.teach.lessons.overlays).toEqual([]);
  });

  it('sets the sweep a link names, and clears the one a link leaves out', () => {
    const link = parseLink(`${formatLink(defaultDesign)}&sweep=0.75,0.5`);
    if (!link.ok) throw new Error(link.error);
    const swept = run(initialState(), linkOpening(link, initialState(), { loadDesign: false }).actions);
    expect(swept.teach.lessons.sweep).toEqual([0.75, 0.5]);
    expect(swept.design).toBe(initialState().design);
    const plain = parseLink(formatLink(defaultDesign));
    if (!plain.ok) throw new Error(plain.error);
    expect(run(swept, linkOpening(plain, swept, { loadDesign: true }).actions).teach.lessons.sweep).toBeNull();
  });
});
