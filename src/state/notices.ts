import { MAX_NOTICES } from '../core/budgets';
import type { Notice, NoticeAction } from './types';

/**
 * The notices with one more at the end: ids increase, and only the newest MAX_NOTICES are kept. A notice
 * with the same text as one shown, or the same cause, replaces it, so that a repeated failure is said once.
 */
export function addNotice(notices: readonly Notice[], kind: Notice['kind'], text: string, cause?: string, action?: NoticeAction): readonly Notice[] {
  const id = notices.reduce((max, notice) => Math.max(max, notice.id), 0) + 1;
  const others = notices.filter((n) => !(n.text === text && n.kind === kind) && (cause === undefined || n.cause !== cause));
  const notice: Notice = { kind, text, id, ...(cause === undefined ? {} : { cause }), ...(action === undefined ? {} : { action }) };
  return [...others, notice].slice(-MAX_NOTICES);
}

/** The notices without the one with this id. */
export function dismissNotice(notices: readonly Notice[], id: number): readonly Notice[] {
  return notices.some((notice) => notice.id === id) ? notices.filter((notice) => notice.id !== id) : notices;
}

/** The notices without those raised by `cause`. */
export function resolveNotices(notices: readonly Notice[], cause: string): readonly Notice[] {
  return notices.some((notice) => notice.cause === cause) ? notices.filter((notice) => notice.cause !== cause) : notices;
}
