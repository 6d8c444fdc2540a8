import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { initialLessons, PIN_TONES, pinTone, reduceLessons, type LessonsAction, type OverlaySeries } from '../../../../src/state/teach/lessons';
import { MAX_ITERATION_LEVEL, MAX_PINS } from '../../../../src/core/budgets';

const pinOf = (label: string): OverlaySeries => ({
  scheme: { family: 'bspline', N: 2, M: 2 }, style: 'dashed', weight: 'normal', label,
  curve: new Float64Array(4), closed: true, phi: { x: new Float64Array(2), y: new Float64Array(2) }, mask: new Float64Array(4),
});

const actionArb: fc.Arbitrary<LessonsAction> = fc.oneof(
  fc.record({ type: fc.constant('lessons/stepLevel' as const), by: fc.constantFrom(1 as const, -1 as const), wrap: fc.boolean() }),
  fc.record({ type: fc.constant('lessons/setLevel' as const), level: fc.double({ min: -20, max: 20 }) }),
  fc.record({ type: fc.constant('lessons/showIterations' as const), shown: fc.boolean(), last: fc.integer({ min: -5, max: 20 }) }),
  fc.record({ type: fc.constant('lessons/setPlaying' as const), playing: fc.boolean() }),
);

describe('reduceLessons', () => {
  it('showFigure sets the figure and part; the same figure again returns the same state', () => {
    const state = reduceLessons(initialLessons, { type: 'lessons/showFigure', figure: 'pitolli-6', part: 1 });
    expect([state.figure, state.part]).toEqual(['pitolli-6', 1]);
    expect(reduceLessons(state, { type: 'lessons/showFigure', figure: 'pitolli-6', part: 1 })).toBe(state);
    expect(reduceLessons(state, { type: 'lessons/showFigure', figure: null })).toMatchObject({ figure: null, part: 0 });
  });

  it('stepLevel walks 0 … last one level at a time; past last it stops (and stops playing) or wraps to 0', () => {
    let state = reduceLessons(initialLessons, { type: 'lessons/showIterations', shown: true, last: 3 });
    const seen = [state.iterations.level];
    for (let k = 0; k < 4; k++) {
      state = reduceLessons(state, { type: 'lessons/stepLevel', by: 1 });
      seen.push(state.iterations.level);
    }
    expect(seen).toEqual([0, 1, 2, 3, 3]);
    state = reduceLessons(reduceLessons(state, { type: 'lessons/setPlaying', playing: true }), { type: 'lessons/stepLevel', by: 1 });
    expect(state.iterations).toMatchObject({ level: 3, playing: false });
    state = reduceLessons(reduceLessons(state, { type: 'lessons/setPlaying', playing: true }), { type: 'lessons/stepLevel', by: 1, wrap: true });
    expect(state.iterations).toMatchObject({ level: 0, playing: true });
    expect(reduceLessons(state, { type: 'lessons/stepLevel', by: -1 }).iterations.level).toBe(0);
  });

  it('keeps the level a whole number in 0 … last and last in 1 … 6, whatever the actions (property)', () => {
    fc.assert(
      fc.property(fc.array(actionArb, { maxLength: 30 }), (actions) => {
        const { iterations } = actions.reduce(reduceLessons, initialLessons);
        expect(Number.isInteger(iterations.level)).toBe(true);
        expect(iterations.level).toBeGreaterThanOrEqual(0);
        expect(iterations.level).toBeLessThanOrEqual(iterations.last);
        expect(iterations.last).toBeGreaterThanOrEqual(1);
        expect(iterations.last).toBeLessThanOrEqual(MAX_ITERATION_LEVEL);
      }),
    );
  });

  it('pin keeps the newest MAX_PINS pins in order, numbered and labelled, and clearPins removes them', () => {
    let state = initialLessons;
    const scheme = { family: 'bspline', N: 2, M: 2 } as const;
    for (let k = 1; k <= MAX_PINS + 2; k++) state = reduceLessons(state, { type: 'lessons/pin', scheme, label: `scheme ${k}` });
    expect(state.pins.map((p) => p.label)).toEqual(['Pin 3: scheme 3', 'Pin 4: scheme 4', 'Pin 5: scheme 5', 'Pin 6: scheme 6']);
    expect(state.pins.map((p) => p.pin)).toEqual([3, 4, 5, 6]);
    expect(reduceLessons(state, { type: 'lessons/unpin', pin: 4 }).pins.map((p) => p.pin)).toEqual([3, 5, 6]);
    expect(reduceLessons(state, { type: 'lessons/clearPins' }).pins).toEqual([]);
  });

  it('gives each of the first PIN_TONES pins its own colour', () => {
    expect(Array.from({ length: PIN_TONES }, (_, i) => pinTone(i + 1))).toEqual([1, 2, 3, 4]);
    expect(pinTone(PIN_TONES + 1)).toBe(1);
  });

  it('setOverlays drops series computed for the previous overlays', () => {
    const computed = reduceLessons(initialLessons, { type: 'lessons/overlaysComputed', series: [pinOf('a')] });
    expect(computed.computed).toHaveLength(1);
    const other = [{ scheme: { family: 'bspline', N: 3, M: 2 }, style: 'solid', weight: 'normal', label: 'N = 3' }] as const;
    expect(reduceLessons(computed, { type: 'lessons/setOverlays', overlays: other }).computed).toEqual([]);
    // The same overlays again (a figure reopened) keep their series: no job would compute them anew.
    expect(reduceLessons(computed, { type: 'lessons/setOverlays', overlays: [] })).toBe(computed);
  });
});
