import type { Action, AppState } from '../state/types';
import type { FrameResult } from '../worker/protocol';

/** Every input becomes an action; the triggering event is passed along for input-to-paint timing. */
export type Dispatch = (action: Action, event?: Event) => void;

/** A view draws from the one state and the newest computed frame; it never keeps its own truth. */
export interface View {
  render(state: AppState, frame: FrameResult | null): void;
}
