/** What a number box remembers between renders; the state stays the only source of the value. */
export interface NumberBoxMemory {
  /** The user has typed since the box last showed the state's value. */
  readonly dirty: boolean;
  /** The state's value at the last render. */
  readonly shown: number | undefined;
}

/**
 * Whether render may replace a number box's text with the state's value: always while the user has not typed;
 * after typing, only once the box has lost focus and the state's value has changed (an undo, a slider),
 * so that neither a half-typed number nor an invalid one with its message is wiped.
 */
export function mayReplaceNumberText(memory: NumberBoxMemory, stateValue: number, focused: boolean): boolean {
  if (!memory.dirty) return true;
  return !focused && !Object.is(memory.shown, stateValue);
}

/** The value a range input's text stands for, rounded for integer parameters; null when it is not a number. */
export function sliderValue(text: string, integer: boolean): number | null {
  if (text.trim() === '') return null;
  const value = Number(text);
  if (!Number.isFinite(value)) return null;
  return integer ? Math.round(value) : value;
}

/** Keys with which a range input changes its value: pressing one starts a gesture. */
export const SLIDER_KEYS: ReadonlySet<string> = new Set([
  'ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'PageUp', 'PageDown', 'Home', 'End',
]);
