import { describe, expect, it } from 'vitest';
import { defaultDesign, initialState } from '../../../src/state/defaults';
import { currentExtras, formatLink, parseLink, stateLink } from '../../../src/state/link/link';
import { linkOpening } from '../../../src/state/link/open';
import { reduce } from '../../../src/state/reducer';
import type { Action, AppState } from '../../../src/state/types';

const run = (state: AppState, actions: readonly Action[]): AppState => actions.reduce(reduce, state);
const errorOf = (hash: string): string => {
  const result = parseLink(hash);
  return result.ok ? 'ok' : result.error;
};
/** The state a link opens to, from a fresh page. */
function opened(link: string): AppState {
  const result = parseLink(link);
  if (!result.ok) throw new Error(result.error);
  return run(initialState(), linkOpening(result, initialState(), { loadDesign: true }).actions);
}

describe('the view keys of Function mode, iterations, cascade, B-basis and comb', () => {
  it('write what is shown and open it again', () => {
    const shown = run(initialState(), [
      { type: 'analysis/setFunctionMode', on: true },
      { type: 'analysis/setExpression', expression: 'x & 1 = #2' },
      { type: 'analysis/setExpression', expression: 'sin(x) * abs(x)' },
      { type: 'analysis/setInterval', interval: [-2.5, 7] },
      { type: 'lessons/showIterations', shown: true, last: 4 },
      { type: 'lessons/setLevel', level: 2 },
      { type: 'lessons/showCascade', shown: true },
      { type: 'analysis/setBBasis', on: true, alpha: 1, beta: 5 },
      { type: 'shape/setComb', on: true },
    ]);
    const link = stateLink(shown);
    expect(link).toContain('&fn=sin(x)%20*%20abs(x)&interval=-2.5,7&iter=2/4&cascade=1&bbasis=1,5&comb=1');
    const back = opened(link);
    expect(back.teach.analysis).toMatchObject({ functionMode: true, expression: 'sin(x) * abs(x)', preset: null, interval: [-2.5, 7] });
    expect(back.teach.analysis.bbasis).toEqual({ on: true, alpha: 1, beta: 5 });
    expect(back.teach.lessons.iterations).toMatchObject({ shown: true, level: 2, last: 4 });
    expect(back.teach.lessons.cascade).toBe(true);
    expect(back.teach.shape.comb).toBe(true);
    expect(currentExtras(back)).toEqual(currentExtras(shown));
  });

  it('keep a preset by name, and leave out what the open figure shows by itself', () => {
    const preset = run(initialState(), [{ type: 'analysis/setFunctionMode', on: true }, { type: 'analysis/setPreset', preset: 'sin' }]);
    expect(currentExtras(preset)).toEqual({ fn: 'sin', interval: [-6, 6] });
    const fig7 = run(initialState(), [{ type: 'figures/open', figure: 'pitolli-7' }]);
    expect(currentExtras(fig7)).toEqual({ fig: 'pitolli-7' });
    const fig2 = run(initialState(), [{ type: 'figures/open', figure: 'pitolli-2' }]);
    expect(currentExtras(fig2)).toEqual({ fig: 'pitolli-2' });
    const stepped = run(fig2, [{ type: 'lessons/setLevel', level: 1 }]);
    expect(currentExtras(stepped)).toEqual({ fig: 'pitolli-2', iter: { level: 1, last: 3 } });
    expect(opened(stateLink(stepped)).teach.lessons.iterations).toMatchObject({ shown: true, level: 1, last: 3 });
    const off = run(fig7, [{ type: 'analysis/setFunctionMode', on: false }]);
    expect(currentExtras(off)).toEqual({ fig: 'pitolli-7', fn: 'off' });
    expect(opened(stateLink(off)).teach.analysis.functionMode).toBe(false);
  });

  it('refuse bad values with a message naming the key and what it allows', () => {
    const base = formatLink(defaultDesign);
    expect(errorOf(`${base}&fn=sin(`)).toMatch(/^fn must be off, a test function \(paper10, abs, step, sin, ramp\) or an expression in x: /);
    expect(errorOf(`${base}&interval=3,1`)).toBe('interval: a must be less than b (got a = 3, b = 1)');
    expect(errorOf(`${base}&interval=1`)).toBe("interval must be two numbers a,b, got '1'");
    expect(errorOf(`${base}&iter=4/3`)).toBe("iter must be level/last with 0 ≤ level ≤ last and 1 ≤ last ≤ 6 (e.g. iter=2/3), got '4/3'");
    expect(errorOf(`${base}&cascade=yes`)).toBe("cascade must be 1 (or be left out), got 'yes'");
    expect(errorOf(`${base}&bbasis=0.5,4`)).toBe('bbasis: α must be an integer');
    expect(errorOf(`${base}&comb=0`)).toBe("comb must be 1 (or be left out), got '0'");
  });
});

describe('fig=…/left', () => {
  it('opens the left panel of a left/right figure alone, and writes itself back', () => {
    const left = opened('#fig=pitolli-6/left');
    expect(left.design.compare).toBeUndefined();
    expect(left.design.scheme).toEqual({ family: 'pitolli', h: 0.75, N: 2, M: 2 });
    expect(left.teach.lessons).toMatchObject({ figure: 'pitolli-6', part: 0 });
    expect(left.teach.lessons.overlays).toHaveLength(4);
    expect(currentExtras(left)).toEqual({ fig: 'pitolli-6/left' });
    const side = opened('#fig=pitolli-6');
    expect(side.design.compare).toEqual({ family: 'pitolli', h: 0.75, N: 2, M: 3 });
    expect(currentExtras(side)).toEqual({ fig: 'pitolli-6' });
    expect(side.teach.lessons.overlays).toEqual(left.teach.lessons.overlays);
  });
});

describe('lang= in a link opened on a running page', () => {
  it('chooses the language when the link has it, and a link without it (a lesson step) keeps the page’s', () => {
    const link = (lang: string) => `#family=bspline&N=3&M=2&closed=1&pts=0,0;1,0;1,1${lang}`;
    const italian = (() => {
      const result = parseLink(link('&lang=it'));
      if (!result.ok) throw new Error(result.error);
      return run(initialState(), linkOpening(result, initialState(), { loadDesign: true }).actions);
    })();
    expect(italian.view.lang).toBe('it');
    const step = parseLink(link(''));
    if (!step.ok) throw new Error(step.error);
    expect(run(italian, linkOpening(step, italian, { loadDesign: true }).actions).view.lang).toBe('it');
  });
});
