import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { designsEqual, validateDesign } from '../../../src/state/design';
import { formatLink } from '../../../src/state/link/link';
import { parseDesignLink } from '../../../src/state/link/designLink';
import { exportJson, importJson } from '../../../src/state/json';
import type { DesignResult } from '../../../src/state/result';
import { designArb } from './arbitraries';

// Every input, however broken, gives either a design that validateDesign accepts as it is,
// or a failure with a message; nothing throws. Runs: 2 × (2000 random + 3000 mutated) = 10,000.

function expectSound(result: DesignResult): void {
  if (result.ok) {
    const again = validateDesign(result.design);
    expect(again.ok && designsEqual(again.design, result.design)).toBe(true);
  } else {
    expect(typeof result.error).toBe('string');
    expect(result.error.length).toBeGreaterThan(0);
  }
}

const NASTY = ['NaN', 'Infinity', '-Infinity', '1e309', '-0', '__proto__', 'constructor', 'prototype', '%', '%E0', '%zz', '&', '=', ';', ',', '"', '{', '}', '[', ']', ':', 'null', 'true', '1e6', '1000001', '-', '.', 'e', '\\u0000', '\u2028', '😀'];

type Mutation = (text: string) => string;

const mutationArb: fc.Arbitrary<Mutation> = fc.oneof(
  fc.nat().map((at) => (t: string) => t.slice(0, at % (t.length + 1))),
  fc.tuple(fc.nat(), fc.string({ maxLength: 1, unit: 'binary' })).map(([at, c]) => (t: string) => {
    const i = at % (t.length + 1);
    return t.slice(0, i) + c + t.slice(i + 1);
  }),
  fc.tuple(fc.nat(), fc.constantFrom(...NASTY)).map(([at, token]) => (t: string) => {
    const i = at % (t.length + 1);
    return t.slice(0, i) + token + t.slice(i);
  }),
  fc.tuple(fc.nat(), fc.nat(40)).map(([at, n]) => (t: string) => {
    const i = at % (t.length + 1);
    return t.slice(0, i) + t.slice(i + n);
  }),
  fc.tuple(fc.nat(), fc.nat(), fc.constantFrom('&', ';', ',', '\n')).map(([a, b, sep]) => (t: string) => {
    const parts = t.split(sep);
    const i = a % parts.length;
    const j = b % parts.length;
    [parts[i], parts[j]] = [parts[j]!, parts[i]!];
    return parts.join(sep);
  }),
  fc.tuple(fc.nat(), fc.constantFrom('&', ';')).map(([a, sep]) => (t: string) => {
    const parts = t.split(sep);
    parts.splice(a % parts.length, 0, parts[a % parts.length]!);
    return parts.join(sep);
  }),
  fc.constantFrom(
    (t: string) => t.replace(/\d+(\.\d+)?/, 'NaN'),
    (t: string) => t.replace(/\d+(\.\d+)?/, '1e309'),
    (t: string) => t.replace(/\d+(\.\d+)?/, '-Infinity'),
    (t: string) => t.replace(/\d+(\.\d+)?/, '1e7'),
    (t: string) => t.replace('{', '{"__proto__": {"x": 1}, '),
    (t: string) => t.replace('"scheme": {', '"scheme": {"constructor": {}, '),
    (t: string) => t.replace('&', '&__proto__=1&'),
    (t: string) => t.replace('family=', 'family=constructor&x='),
  ),
);

const mutatedArb = (source: (design: never) => string) =>
  fc.tuple(designArb, fc.array(mutationArb, { minLength: 1, maxLength: 3 })).map(([design, mutations]) =>
    mutations.reduce((text, mutate) => mutate(text), source(design as never)),
  );

const computedFor = () => ({
  mask: Float64Array.from([0.25, 0.75, 0.75, 0.25]),
  dilation: 2,
  curve: Float64Array.from([0, 0, 1, 1]),
  phi: { x: Float64Array.from([0, 1]), y: Float64Array.from([0, 0]) },
  level: 3,
});

describe('fuzz', () => {
  it('parseDesignLink survives 2000 random strings', () => {
    fc.assert(fc.property(fc.string({ maxLength: 200, unit: 'binary' }), (text) => expectSound(parseDesignLink(text))), { numRuns: 2000 });
  });

  it('parseDesignLink survives 3000 mutated valid links', () => {
    fc.assert(fc.property(mutatedArb((d) => formatLink(d)), (text) => expectSound(parseDesignLink(text))), { numRuns: 3000 });
  });

  it('importJson survives 2000 random JSON values and strings', () => {
    const arb = fc.oneof(fc.json({ maxDepth: 4 }), fc.string({ maxLength: 200 }), fc.jsonValue({ maxDepth: 3 }).map((v) => JSON.stringify({ format: 'ripplet/1', scheme: v, controlPoints: v })));
    fc.assert(fc.property(arb, (text) => expectSound(importJson(text))), { numRuns: 2000 });
  });

  it('importJson survives 3000 mutated valid files', () => {
    fc.assert(fc.property(mutatedArb((d) => exportJson(d, computedFor())), (text) => expectSound(importJson(text))), { numRuns: 3000 });
  });

  it('refuses 10^6 points in a link and in a file', () => {
    const pts = '0,0;'.repeat(1_000_000);
    const link = parseDesignLink(`#family=bspline&N=3&M=2&pts=${pts}`);
    expect(link.ok).toBe(false);
    const file = exportJson({ scheme: { family: 'bspline', N: 3, M: 2 }, points: [[0, 0], [1, 0]], closed: true, ends: 'free', level: 'auto' }, computedFor());
    const points = `[${'[0,0],'.repeat(1_000_000)}[0,0]]`;
    const result = importJson(file.replace('"controlPoints": [\n    [0, 0],\n    [1, 0]\n  ]', `"controlPoints": ${points}`));
    expect(result).toEqual({ ok: false, error: 'controlPoints has 1000001 points; at most 5000' });
  });
});
