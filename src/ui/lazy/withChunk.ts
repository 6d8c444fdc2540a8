import type { Chunk } from './chunk';
import { loadErrorText } from './loadError';

/**
 * Runs `use` with the chunk's module: in this very task when it has loaded (a click does its work at once, as
 * before), else when it arrives. A chunk that cannot be loaded becomes a message naming what could not be done.
 */
export function withChunk<M>(chunk: Chunk<M>, what: string, failed: (text: string) => void, use: (module: M) => void): void {
  const module = chunk.loaded();
  if (module !== null) return use(module);
  chunk.load().then(use, (error: unknown) => failed(loadErrorText(what, error)));
}
