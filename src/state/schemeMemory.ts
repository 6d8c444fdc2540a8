import { choiceOf, schemeForChoice } from './params';
import type { Scheme, SchemeChoice } from './types';

/** The last scheme used in each entry of the Scheme selector, so that switching away and back restores it. */
export type SchemeMemory = Readonly<Partial<Record<SchemeChoice, Scheme>>>;

/** The memory after the scheme changed from `from` to `to`: `from` is remembered when the selector entry changed. */
export function rememberScheme(memory: SchemeMemory, from: Scheme, to: Scheme): SchemeMemory {
  const choice = choiceOf(from);
  if (from === to || choice === choiceOf(to) || memory[choice] === from) return memory;
  return { ...memory, [choice]: from };
}

/** The scheme a selector entry switches to: the one last used there, else the current scheme converted (params.ts). */
export function recalledScheme(memory: SchemeMemory, current: Scheme, choice: SchemeChoice): Scheme {
  if (choiceOf(current) === choice) return current;
  return memory[choice] ?? schemeForChoice(current, choice);
}
