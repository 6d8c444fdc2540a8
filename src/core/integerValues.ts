import { integerValuesOf } from './internal/integerValues';
import { checkMask, checkSumRule, supportLength } from './support';
import type { CheckedMask, Mask } from './types';
import { MAX_INTEGER_SUPPORT } from './budgets';

/**
 * φ(0), …, φ(L): the eigenvector of T[i][j] = a_(Mi−j) for eigenvalue 1 whose entries add to 1 (docs/math.md).
 * When that eigenvalue is not simple (the box, a shifted box: φ has jumps at integers), the values are the
 * averages (φ(t−) + φ(t+))/2 of the one-sided limits, which satisfy the refinement equation as well.
 */
export function integerValues(mask: Mask): Float64Array {
  return checkedIntegerValues(checkMask(mask));
}

/** integerValues of a mask its caller has checked: the sum rule and the support length are still checked here. */
export function checkedIntegerValues(checked: CheckedMask): Float64Array {
  checkSumRule(checked);
  const L = supportLength(checked);
  if (L > MAX_INTEGER_SUPPORT) {
    throw new RangeError(`mask support L = ${L} is too long for φ at the integers; L must be at most ${MAX_INTEGER_SUPPORT}.`);
  }
  return integerValuesOf(checked);
}
