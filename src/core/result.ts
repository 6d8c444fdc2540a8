/** A refused input, with a message that names what is wrong and what is allowed. */
export interface Failure {
  readonly ok: false;
  readonly error: string;
}

/**
 * What a call that can fail without throwing returns: ok with its fields (`Result<{ design: Design }>`), or
 * a Failure saying why. The one result type of every layer; the core itself throws RangeErrors.
 */
export type Result<T extends object = object> = ({ readonly ok: true } & T) | Failure;
