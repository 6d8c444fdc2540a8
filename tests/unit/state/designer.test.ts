import { describe, expect, it } from 'vitest';
import { initialState } from '../../../src/state/defaults';
import { HINTS } from '../../../src/state/designer/index';
import { DESIGNER_KEY, loadPrefs, parsePrefs, savePrefs } from '../../../src/state/designer/prefs';
import { reduce } from '../../../src/state/reducer';
import { memoryStorage } from './arbitraries';

describe('designer state', () => {
  it('turns the grid on with snapping, but not off', () => {
    const snapped = reduce(initialState(), { type: 'designer/setSnap', on: true });
    expect(snapped.designer).toMatchObject({ snap: true, grid: true });
    expect(reduce(snapped, { type: 'designer/setSnap', on: false }).designer).toMatchObject({ snap: false, grid: true });
    expect(reduce(snapped, { type: 'designer/setGrid', on: false }).designer).toMatchObject({ snap: true, grid: false });
  });

  it('shows hints in their fixed order, and a dismissed one goes for good', () => {
    const shown = reduce(initialState(), { type: 'designer/showHints', hints: ['figure', 'drag'] });
    expect(shown.designer.hints).toEqual(['drag', 'figure']);
    expect(reduce(shown, { type: 'designer/dismissHint', hint: 'drag' }).designer.hints).toEqual(['figure']);
  });

  it('keeps the hover point out of the design and its history, and ignores non-finite points', () => {
    const start = initialState();
    const hovered = reduce(start, { type: 'designer/hover', point: [0.5, 0.25] });
    expect(hovered.designer.hover).toEqual([0.5, 0.25]);
    expect(hovered.design).toBe(start.design);
    expect(hovered.history).toBe(start.history);
    expect(reduce(hovered, { type: 'designer/hover', point: [0.5, 0.25] })).toBe(hovered);
    expect(reduce(hovered, { type: 'designer/hover', point: [Number.NaN, 0] })).toBe(hovered);
    expect(reduce(hovered, { type: 'designer/hover', point: null }).designer.hover).toBeNull();
  });
});

describe('designer preferences', () => {
  it('read back what was saved', () => {
    const storage = memoryStorage();
    const prefs = { grid: true, snap: false, dismissed: ['slider'] as const };
    expect(savePrefs(storage, prefs)).toBe(true);
    expect(loadPrefs(storage)).toEqual(prefs);
  });

  it('read damaged or foreign text as the defaults, field by field', () => {
    expect(parsePrefs('{')).toEqual({ grid: false, snap: false, dismissed: [] });
    expect(parsePrefs('[1]')).toEqual({ grid: false, snap: false, dismissed: [] });
    expect(parsePrefs('{"grid":"yes","dismissed":["drag","evil",3]}')).toEqual({ grid: false, snap: false, dismissed: ['drag'] });
    expect(HINTS).toHaveLength(3);
  });

  it('survive storage that throws', () => {
    const broken = { getItem: () => { throw new Error('denied'); }, setItem: () => { throw new Error('denied'); }, removeItem: () => {}, length: 0, key: () => null };
    expect(loadPrefs(broken).dismissed).toEqual([]);
    expect(savePrefs(broken, { grid: true, snap: true, dismissed: [] })).toBe(false);
    expect(DESIGNER_KEY).toBe('ripplet:designer');
  });
});
