import type { DesignResult } from '../result';
import type { Action, AppState } from '../types';
import type { Read } from './read';

/**
 * A key of the link that is not part of the design: what is shown around it (a figure, a sweep of h, a
 * presentation mode). Such keys never reach the design, the autosave or the undo history.
 */
export interface ExtraKey<T> {
  /** Reads the key's text: the value, or a message naming the key and what it allows. */
  read(text: string): Read<T>;
  /** The value as link text (numbers through formatNumber, so never with '+'). */
  write(value: T): string;
  /** The value the app shows now; undefined leaves the key out of the link. */
  current(state: AppState): T | undefined;
  /**
   * The actions that show the value, or that take away what the state shows when the link has no such key
   * (undefined); a warning when the value names nothing that exists.
   */
  open(value: T | undefined, state: AppState): { readonly actions: readonly Action[]; readonly warning?: string };
  /** The design to open when the link holds no family (fig=pitolli-1 alone), or why there is none. */
  design?(value: T): DesignResult;
}

/** A key of any value type, as the registry holds them (a value type is checked where the key is written). */
// eslint-disable-next-line @typescript-eslint/no-explicit-any -- the registry holds keys of every value type
export type SomeExtraKey = ExtraKey<any>;
