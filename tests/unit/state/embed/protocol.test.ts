import { describe, expect, it } from 'vitest';
import { initialState } from '../../../../src/state/defaults';
import { readPatch } from '../../../../src/state/embed/designPatch';
import { originAllowed, readOrigins } from '../../../../src/state/embed/origins';
import { embedState, readHostMessage, setActions } from '../../../../src/state/embed/protocol';
import { reduce } from '../../../../src/state/reducer';
import { splitViewOptions, withViewOptions } from '../../../../src/state/viewOptions';
import type { AppState } from '../../../../src/state/types';

const apply = (state: AppState, design: unknown): AppState => {
  const set = setActions(state, design);
  if (!set.ok) throw new Error(set.reason);
  return set.actions.reduce(reduce, state);
};

describe('readHostMessage', () => {
  it('reads get and set, and leaves other libraries’ messages alone', () => {
    expect(readHostMessage({ type: 'ripplet:get', id: 7 })).toEqual({ kind: 'get', id: 7 });
    expect(readHostMessage({ type: 'ripplet:set', design: { h: 0.25 } })).toEqual({ kind: 'set', design: { h: 0.25 } });
    expect(readHostMessage({ type: 'ripplet:set', version: 1, h: 0.25 })).toEqual({ kind: 'set', design: { h: 0.25 } });
    for (const other of [null, 'ripplet:get', 42, [], { type: 'reveal:slide' }, { type: 3 }]) expect(readHostMessage(other)).toEqual({ kind: 'other' });
  });

  it('refuses an unknown type or another version, with a reason', () => {
    expect(readHostMessage({ type: 'ripplet:explode' })).toMatchObject({ kind: 'refused', reason: expect.stringContaining("unknown message type 'ripplet:explode'") });
    expect(readHostMessage({ type: 'ripplet:get', version: 2 })).toMatchObject({ kind: 'refused', reason: expect.stringContaining('version') });
  });
});

describe('ripplet:set', () => {
  const start = initialState();

  it('applies several keys as one undo step', () => {
    const next = apply(start, { h: 0.25, closed: false, points: [[0, 0], [1, 0], [2, 1], [3, 0], [4, 0]] });
    expect(next.design.scheme).toEqual({ family: 'pitolli', h: 0.25, N: 2, M: 3 });
    expect(next.design.closed).toBe(false);
    expect(next.design.points).toEqual([[0, 0], [1, 0], [2, 1], [3, 0], [4, 0]]);
    expect(next.history.past).toEqual([start.design]);
    expect(reduce(next, { type: 'history/undo' }).design).toBe(start.design);
  });

  it('switches the scheme, taking the parameters given and the family’s own for the rest', () => {
    const next = apply(start, { scheme: 'bspline', n: 4 });
    expect(next.design.scheme.family).toBe('bspline');
    expect((next.design.scheme as { N: number }).N).toBe(4);
  });

  it('refuses what a link refuses, in the same words', () => {
    expect(readPatch(start, { h: 7 })).toMatchObject({ ok: false, error: expect.stringMatching(/^scheme: h must be/) });
    expect(readPatch(start, { h: 'x' })).toMatchObject({ ok: false, error: "h must be a finite number, got 'x'" });
    expect(readPatch(start, { scheme: 'nurbs' })).toMatchObject({ ok: false, error: expect.stringContaining("unknown scheme 'nurbs'") });
    expect(readPatch(start, { colour: 'red' })).toMatchObject({ ok: false, error: expect.stringContaining("unknown key 'colour'") });
    expect(readPatch(start, { scheme: 'bspline', h: 0.5 })).toMatchObject({ ok: false, error: expect.stringContaining('h is not a parameter of scheme bspline') });
    expect(readPatch(start, { points: [[0, 0]] })).toMatchObject({ ok: false, error: expect.stringContaining('points: a closed curve needs at least 2') });
    expect(readPatch(start, { points: [[0, Number.NaN], [1, 1]] })).toMatchObject({ ok: false, error: 'points: point 1 must be [x, y] with finite numbers' });
    expect(readPatch(start, 'h=0.5')).toMatchObject({ ok: false });
    expect(readPatch(start, { figure: 'pitolli-99' })).toMatchObject({ ok: false, error: expect.stringContaining("no figure 'pitolli-99'") });
  });

  it('opens a figure with its design, the keys given on top', () => {
    const next = apply(start, { figure: 'pitolli-4' });
    expect(next.teach.lessons.figure).toBe('pitolli-4');
    expect(embedState(next).view.figure).toBe('pitolli-4');
    expect(embedState(apply(next, { figure: null })).view.figure).toBeNull();
  });

  it('gives back what it reads: a state’s design set again changes nothing', () => {
    const next = apply(start, { h: 0.25 });
    const { design } = embedState(next);
    expect(design).toMatchObject({ scheme: 'pitolli', h: 0.25, N: 2, M: 3, closed: true });
    expect(setActions(next, design)).toEqual({ ok: true, actions: [] });
  });
});

describe('origin=', () => {
  it('reads bare origins and refuses paths, other schemes and junk', () => {
    expect(readOrigins('https://course.example,http://localhost:8080')).toEqual({ ok: true, value: ['https://course.example', 'http://localhost:8080'] });
    for (const bad of ['https://course.example/page', 'javascript:alert(1)', 'course.example', '']) expect(readOrigins(bad).ok).toBe(false);
    expect(originAllowed(['https://course.example'], 'https://evil.example')).toBe(false);
    expect(originAllowed(undefined, 'https://any.example')).toBe(true);
  });

  it('is a view key: split off the link, and written back after embed=1', () => {
    const split = splitViewOptions('#h=1&embed=1&origin=https://course.example');
    expect(split.view).toEqual({ present: false, embed: true, origin: ['https://course.example'] });
    expect(split.rest).toBe('#h=1');
    expect(withViewOptions('#h=1', split.view)).toBe('#h=1&embed=1&origin=https://course.example');
    expect(splitViewOptions('#embed=1&origin=ftp://x').error).toContain('origin must be');
  });
});
