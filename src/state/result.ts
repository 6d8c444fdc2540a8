import type { Result } from '../core/index';
import type { Design } from './types';

export type { Failure, Result } from '../core/index';

/** A design read from a link, a file or storage, or the reason it could not be read. */
export type DesignResult = Result<{ readonly design: Design }>;
