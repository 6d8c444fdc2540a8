import type { LocaleTag } from '../../i18n/locales';
import type { DesignResult } from '../../state/result';

/** Main thread → import worker: read and check one file, and say what is wrong in the page's language. The newest id wins. */
export interface ImportRequest {
  readonly id: number;
  readonly file: File;
  readonly locale: LocaleTag;
}

/** Import worker → main thread: how far it has read, then what the file holds. */
export type ImportResponse =
  | { readonly id: number; readonly type: 'progress'; readonly phase: 'reading'; readonly loaded: number; readonly total: number }
  | { readonly id: number; readonly type: 'progress'; readonly phase: 'checking' }
  | { readonly id: number; readonly type: 'done'; readonly result: DesignResult };
