import fc from 'fast-check';
import { minimumPoints } from '../../../src/core/index';
import { makeMask } from '../../../src/schemes/index';
import { gppBound } from '../../../src/schemes/index';
import type { Design, Point, Scheme } from '../../../src/state/types';

/** Freezes a value and everything reachable from it, so that any mutation throws in strict mode. */
export function deepFreeze<T>(value: T): T {
  if (typeof value === 'object' && value !== null && !Object.isFrozen(value)) {
    Object.freeze(value);
    for (const key of Object.keys(value)) deepFreeze((value as Record<string, unknown>)[key]);
  }
  return value;
}

const whole = (min: number, max: number) => fc.integer({ min, max });
const real = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });

/** Every scheme the UI can produce, with parameters inside their slider ranges. */
export const schemeArb: fc.Arbitrary<Scheme> = fc.oneof(
  fc.record({ family: fc.constant('bspline' as const), N: whole(0, 12), M: whole(2, 5) }),
  fc.record({ family: fc.constant('pitolli' as const), h: real(-0.5, 2), N: whole(2, 12), M: whole(2, 3) }),
  fc.record({ m: whole(2, 10), d: real(0.001, 3.99) }).map(({ m, d }) => ({ family: 'gpp' as const, m, h: gppBound(m) + d })),
  fc.record({ m: whole(4, 10), l: real(-2, 6), d: real(0.001, 3.99) }).map(({ m, l, d }) => ({ family: 'gpp' as const, m, l, h: gppBound(m, l) + d })),
);

export const pointArb: fc.Arbitrary<Point> = fc.tuple(real(-1e6, 1e6), real(-1e6, 1e6));

/**
 * Valid designs: any scheme, ends and level, open or closed, with as many points anywhere in the allowed square
 * as the curve needs (2 closed, the support length L open) and up to 40 more.
 */
export const designArb: fc.Arbitrary<Design> = fc
  .record({ scheme: schemeArb, closed: fc.boolean() })
  .chain(({ scheme, closed }) => {
    const fewest = minimumPoints(makeMask(scheme), closed);
    return fc.record({
      scheme: fc.constant(scheme),
      points: fc.array(pointArb, { minLength: fewest, maxLength: fewest + 40 }),
      closed: fc.constant(closed),
      ends: fc.constantFrom('free' as const, 'interpolate' as const),
      level: fc.oneof(fc.constant('auto' as const), whole(0, 12)),
    });
  });

/** A Map-backed Storage stand-in. */
export function memoryStorage(): Storage & { readonly data: Map<string, string> } {
  const data = new Map<string, string>();
  return {
    data,
    get length() {
      return data.size;
    },
    clear: () => data.clear(),
    getItem: (key) => data.get(key) ?? null,
    key: (i) => [...data.keys()][i] ?? null,
    removeItem: (key) => void data.delete(key),
    setItem: (key, value) => void data.set(key, String(value)),
  };
}

/** A DOMException-like error with the given name, as browsers throw from storage. */
export function storageError(name: string): Error {
  const error = new Error(`${name} thrown by the fake storage`);
  error.name = name;
  return error;
}
