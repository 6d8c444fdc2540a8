import { MAX_NOTICES } from './limits';
import type { Notice } from './types';

/** The notices with one more at the end: ids increase, and only the newest MAX_NOTICES are kept. */
export function addNotice(notices: readonly Notice[], kind: Notice['kind'], text: string): readonly Notice[] {
  const id = notices.reduce((max, notice) => Math.max(max, notice.id), 0) + 1;
  return [...notices, { kind, text, id }].slice(-MAX_NOTICES);
}

/** The notices without the one with this id. */
export function dismissNotice(notices: readonly Notice[], id: number): readonly Notice[] {
  return notices.some((notice) => notice.id === id) ? notices.filter((notice) => notice.id !== id) : notices;
}
