import { formatLink } from './link/link';
import { type LinkExtras } from './link/extras';
import type { Design } from './types';

export interface HashWriter {
  /** Asks for the design's link (with the lessons' figure and sweep keys) to be written; the write may wait up to throttleMs. */
  update(design: Design, extras?: LinkExtras): void;
  /** Writes a waiting link now (on pagehide). */
  flush(): void;
}

/**
 * Keeps the URL's share link in step with the design without rewriting it on every drag event: the first
 * change is written at once, later ones at most once per throttleMs, and an unchanged link never.
 */
export function createHashWriter(replace: (hash: string) => void, throttleMs = 250): HashWriter {
  let pending: { readonly design: Design; readonly extras: LinkExtras | undefined } | null = null;
  let timer: ReturnType<typeof setTimeout> | null = null;
  let written: string | null = null;

  function write(): boolean {
    if (pending === null) return false;
    const hash = formatLink(pending.design, pending.extras);
    pending = null;
    if (hash === written) return false;
    written = hash;
    replace(hash);
    return true;
  }

  function tick(): void {
    timer = write() ? setTimeout(tick, throttleMs) : null;
  }

  return {
    update(design, extras) {
      pending = { design, extras };
      if (timer === null) tick();
    },
    flush() {
      if (timer !== null) clearTimeout(timer);
      timer = null;
      write();
    },
  };
}
