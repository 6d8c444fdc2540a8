import { MAX_VALUES, MAX_WORK } from './budgets';

// The checks against the budgets of one core call; above core's floor, which imports no budget.

/** Throws unless `count` values fit under the cap MAX_VALUES; `what` names the call in the message. */
export function checkOutputSize(count: number, what: string): void {
  if (!(count <= MAX_VALUES)) {
    throw new RangeError(`${what} would produce ${count} values, more than the cap of ${MAX_VALUES} (2^22); lower the level.`);
  }
}

/** Throws unless about `work` multiply-adds fit under MAX_WORK; `what` names the call in the message. */
export function checkWork(work: number, what: string): void {
  if (!(work <= MAX_WORK)) {
    throw new RangeError(`${what} would take about ${Number(work.toPrecision(3))} multiply-adds, more than the cap of ${MAX_WORK} (2^27); lower the level or shorten the mask.`);
  }
}
