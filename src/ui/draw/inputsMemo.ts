/**
 * A view's inputs at its last render, so that a render whose inputs are all unchanged can return at once.
 * References are compared with Object.is; number arrays by value, since every frame from the worker brings
 * new arrays even when their contents (the mask, φ) are those already drawn.
 */
export interface InputsMemo {
  /** Whether any input differs from the previous call's (the first call always differs); remembers the new ones. */
  changed(refs: readonly unknown[], arrays?: readonly (ArrayLike<number> | null | undefined)[]): boolean;
  /** Forgets the inputs, so that the next call reports a change. */
  reset(): void;
}

/** Whether two number arrays (or two absent ones) hold the same values in the same order; NaN equals NaN. */
export function sameNumbers(a: ArrayLike<number> | null | undefined, b: ArrayLike<number> | null | undefined): boolean {
  if (a === b) return true;
  if (a == null || b == null || a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return false;
  return true;
}

/** Whether two lists have the same length and Object.is-equal entries. */
export function sameRefs(a: readonly unknown[], b: readonly unknown[]): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (!Object.is(a[i], b[i])) return false;
  return true;
}

/** A memo of a view's inputs; see InputsMemo. */
export function createInputsMemo(): InputsMemo {
  let refs: readonly unknown[] | null = null;
  let arrays: readonly (ArrayLike<number> | null | undefined)[] = [];
  return {
    changed(nextRefs, nextArrays = []) {
      const same =
        refs !== null &&
        sameRefs(refs, nextRefs) &&
        arrays.length === nextArrays.length &&
        nextArrays.every((values, i) => sameNumbers(arrays[i], values));
      refs = nextRefs;
      // Frames are never mutated, so holding the arrays themselves is enough to compare by value later.
      arrays = nextArrays;
      return !same;
    },
    reset() {
      refs = null;
      arrays = [];
    },
  };
}
