import { MAX_CASCADE_LEVEL, MAX_CASCADE_VALUES } from '../../core/budgets';
import { type Scheme, makeMask } from '../../schemes/index';
import { cascadeIterate, maskInfo, refinableValues, type Samples, supportLength } from '../../core/index';
import { checkLevel, phiValueCount } from '../requestGuard';


export interface CascadeInput {
  readonly scheme: Scheme;
  /** Iterates at levels 1 … levels. */
  readonly levels: number;
}

/** How the iterates behave: the max error falls, or it does not (a discontinuous φ, or a divergent cascade). */
export type CascadeVerdict = 'uniform' | 'notUniform';

export interface CascadeOutput {
  readonly iterates: readonly Samples[];
  /** The exact φ at the finest level. */
  readonly exact: Samples;
  /** Largest |iterate − φ| at each level, on that level's grid i / M^j (an iterate is 0 past its end). */
  readonly errors: Float64Array;
  /** Σ |iterate − φ| / M^j at each level: the L¹ error of the step function the iterate defines. */
  readonly l1Errors: Float64Array;
  readonly verdict: CascadeVerdict;
  /** φ is not continuous (the mask has no factor 1 + z + … + z^(M−1) beyond the first). */
  readonly discontinuous: boolean;
}

/** Whether a sequence of maximum errors is falling: the last level's is below 0.9 times the first and the one before. */
export function isDecreasing(errors: ArrayLike<number>): boolean {
  const count = errors.length;
  if (count < 2) return true;
  const first = errors[0]!;
  const before = errors[count - 2]!;
  const last = errors[count - 1]!;
  return last < 0.9 * first && last <= before;
}

/**
 * The plain cascade iterates c^j (the unit impulse subdivided j times, at x = i / M^j) beside the exact φ on the
 * same grid, with the maximum and L¹ errors at each level j = 1 … levels.
 */
export function cascade(input: CascadeInput): CascadeOutput {
  checkLevel(input.levels, 'levels');
  if (input.levels < 1 || input.levels > MAX_CASCADE_LEVEL) {
    throw new RangeError(`levels must be an integer in [1, ${MAX_CASCADE_LEVEL}], got ${input.levels}.`);
  }
  const mask = makeMask(input.scheme);
  supportLength(mask);
  let total = 0;
  for (let level = 1; level <= input.levels; level++) total += 2 * phiValueCount(mask, level);
  if (total > MAX_CASCADE_VALUES) throw new RangeError(`levels = ${input.levels} would compute ${total} values, more than ${MAX_CASCADE_VALUES}; lower levels.`);
  const iterates: Samples[] = [];
  const errors = new Float64Array(input.levels);
  const l1Errors = new Float64Array(input.levels);
  let exact: Samples = { x: new Float64Array(0), y: new Float64Array(0) };
  for (let level = 1; level <= input.levels; level++) {
    const iterate = cascadeIterate(mask, level);
    exact = refinableValues(mask, level);
    let worst = 0;
    let sum = 0;
    for (let i = 0; i < exact.y.length; i++) {
      const error = Math.abs((iterate.y[i] ?? 0) - exact.y[i]!);
      worst = Math.max(worst, error);
      sum += error;
    }
    errors[level - 1] = worst;
    l1Errors[level - 1] = sum / mask.dilation ** level;
    iterates.push(iterate);
  }
  return {
    iterates,
    exact,
    errors,
    l1Errors,
    verdict: isDecreasing(errors) ? 'uniform' : 'notUniform',
    discontinuous: jumps(maskInfo(mask)),
  };
}

/** Whether φ has jumps but stays bounded: maskInfo's continuity where it gives one, else its smoothness (−1). */
function jumps(info: ReturnType<typeof maskInfo>): boolean {
  const { continuity } = info as { readonly continuity?: string };
  return continuity === undefined ? info.smoothness < 0 : continuity === 'discontinuous';
}
