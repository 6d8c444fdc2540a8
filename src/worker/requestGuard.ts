import { MAX_VALUES } from '../core/budgets';
import { phiSampleCount, type Mask } from '../core/index';

/** Throws unless `value` is an integer ≥ 0, naming the parameter as the core does. */
export function checkLevel(value: number, name: string): void {
  if (!Number.isInteger(value) || value < 0) throw new RangeError(`${name} must be an integer ≥ 0, got ${String(value)}.`);
}

/**
 * Throws unless `values` numbers fit the hard budget MAX_VALUES. The worker computes the level it is asked
 * (planFrame chose it); this only refuses a message no planner would send, before any memory is taken for it.
 */
export function checkBudget(values: number, what: string): void {
  if (!(values <= MAX_VALUES)) {
    throw new RangeError(`${what} would make ${values} values, more than the budget of ${MAX_VALUES} (2^22); ask for a lower level.`);
  }
}

/** Numbers that refinableValues(mask, level) produces: x and y. */
export function phiValueCount(mask: Mask, level: number): number {
  return 2 * phiSampleCount(mask, level);
}
