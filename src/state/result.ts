import type { Design } from './types';

/** A rejected input, with a message that names what is wrong and what is allowed. */
export interface Failure {
  readonly ok: false;
  readonly error: string;
}

/** A design read from a link, a file or storage, or the reason it could not be read. */
export type DesignResult = { readonly ok: true; readonly design: Design } | Failure;
