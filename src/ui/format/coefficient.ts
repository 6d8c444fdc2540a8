import { fractionText, toFraction } from '../../text/fraction';
import { localNumber } from './localNumber';

/** The visible label of a mask coefficient: its exact fraction when it is a simple rational, else 4 digits. */
export function coefficientLabel(value: number): string {
  const fraction = toFraction(value);
  return fraction ? fractionText(fraction) : localNumber(value, 4);
}

/** The tooltip of coefficient a_k, "a3 = 0.75": String(value) is the shortest text that reads back as value. */
export function coefficientTitle(index: number, value: number): string {
  return `a${index} = ${String(value)}`;
}
