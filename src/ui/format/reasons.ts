import type { MessageRef, Regularity, TotalPositivity } from '../../core/index';
import { say, sayClauses } from '../../i18n/catalog';

// The core names its reasons by key (core/message.ts); they are said here, in the page's language. The English text
// beside each is the package's, and stands in for a reason that came without its message.

/** Why a paper proves φ totally positive, or why none does. */
export function tpReasonText(tp: TotalPositivity): string {
  return tp.message === undefined ? tp.reason : say(tp.message);
}

/** The smoothness test and its numbers. */
export function regularityText(info: Regularity): string {
  return info.testMessage === undefined ? info.test : sayClauses(info.testMessage);
}

/** A message of the core, or its English where it has none. */
export function messageText(message: MessageRef | undefined, english: string): string {
  return message === undefined ? english : say(message);
}
