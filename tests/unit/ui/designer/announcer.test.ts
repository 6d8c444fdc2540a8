import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { defaultDesign } from '../../../../src/state/defaults';
import { pointsFromText } from '../../../../src/state/points/text';
import type { Point } from '../../../../src/state/types';
import { pointsChange } from '../../../../src/ui/designer/announcer';
import { handleLabel } from '../../../../src/ui/editor/handleLabel';
import { insertKeyAction, pointAfter } from '../../../../src/ui/editor/insertKey';
import { historyKey } from '../../../../src/ui/shortcuts';

const press = (key: string, mods: Partial<Record<'ctrlKey' | 'metaKey' | 'altKey' | 'shiftKey', boolean>> = {}) => ({
  key, ctrlKey: false, metaKey: false, altKey: false, shiftKey: false, ...mods,
});
const square: Point[] = [[0, 0], [1, 0], [1, 1], [0, 1]];
const pointList = fc.array(fc.tuple(fc.integer({ min: -50, max: 50 }), fc.integer({ min: -50, max: 50 })), { minLength: 2, maxLength: 12 });

describe('handleLabel', () => {
  it('names the point by its number and its coordinates to four decimals', () => {
    expect(handleLabel(2, [0.5, 2 / 3])).toBe('Control point 3 at (0.5, 0.6667)');
    expect(handleLabel(0, [-0, -1e-9])).toBe('Control point 1 at (0, 0)');
  });
});

describe('pointsChange', () => {
  it('says which point moved, was inserted or was removed', () => {
    expect(pointsChange(square, square)).toBeNull();
    expect(pointsChange(square, [[0, 0], [1.5, 0], [1, 1], [0, 1]])).toBe('Point 2 moved to (1.5, 0)');
    expect(pointsChange(square, [[0, 0], [1, 0], [1, 0.5], [1, 1], [0, 1]])).toBe('Point 3 inserted at (1, 0.5)');
    expect(pointsChange(square, [[0, 0], [1, 1], [0, 1]])).toBe('Point 2 removed');
    expect(pointsChange(square, [[0, 0], [2, 0], [2, 2], [0, 2]])).toBe('3 points changed');
    expect(pointsChange(square, [[5, 5], [6, 6]])).toBe('The polygon now has 2 points');
  });

  it('names the inserted point for any insertion into any polygon', () => {
    fc.assert(
      fc.property(pointList, fc.nat(), fc.tuple(fc.integer(), fc.integer()), (list, at, p) => {
        const k = at % (list.length + 1);
        const after = [...list.slice(0, k), p, ...list.slice(k)] as Point[];
        const said = pointsChange(list, after)!;
        // Inserting a copy of a neighbour is ambiguous about which copy is new: either number is right.
        const number = Number(/^Point (\d+) inserted/.exec(said)?.[1]);
        expect(after[number - 1]).toEqual(p);
      }),
    );
  });
});

describe('Insert key', () => {
  it('inserts halfway to the next point, wrapping on a closed polygon', () => {
    expect(pointAfter(square, 1, true)).toEqual([1, 0.5]);
    expect(pointAfter(square, 3, true)).toEqual([0, 0.5]);
  });

  it('extends an open polygon past its last point by half the last edge', () => {
    expect(pointAfter(square, 3, false)).toEqual([-0.5, 1]);
  });

  it('answers Insert and I without modifiers, with the index after the focused point', () => {
    const design = { ...defaultDesign, points: square };
    expect(insertKeyAction(press('Insert'), 1, design)).toEqual({ type: 'design/insertPoint', index: 2, point: [1, 0.5] });
    expect(insertKeyAction(press('i'), 0, design)).toMatchObject({ index: 1 });
    expect(insertKeyAction(press('i', { ctrlKey: true }), 0, design)).toBeNull();
    expect(insertKeyAction(press('Delete'), 0, design)).toBeNull();
    expect(insertKeyAction(press('Insert'), 9, design)).toBeNull();
  });
});

describe('historyKey', () => {
  it('reads Ctrl/Cmd+Z as undo and Shift+Ctrl/Cmd+Z or Ctrl+Y as redo', () => {
    expect(historyKey(press('z', { ctrlKey: true }))).toBe('history/undo');
    expect(historyKey(press('Z', { metaKey: true, shiftKey: true }))).toBe('history/redo');
    expect(historyKey(press('y', { ctrlKey: true }))).toBe('history/redo');
    expect(historyKey(press('z'))).toBeNull();
    expect(historyKey(press('z', { ctrlKey: true, altKey: true }))).toBeNull();
  });
});

describe('pointsFromText', () => {
  it('reads a path when the text starts with M, and CSV otherwise', () => {
    // y up, mirrored within the nodes' y range [0, 2]: 2 − y.
    expect(pointsFromText('  M0 0 L 2 0 L 2 2 z')).toMatchObject({ ok: true, points: [[0, 2], [2, 2], [2, 0]], closed: true });
    expect(pointsFromText('0,0\n2,0')).toMatchObject({ ok: true, points: [[0, 0], [2, 0]] });
    // A curve is kept to fit a polygon to, not refused.
    expect(pointsFromText('M0 0 Q 1 1 2 0')).toMatchObject({ ok: true, path: { chosen: 0, subpaths: [{ curved: true, commands: 'M Q', closed: false }] } });
  });
});
