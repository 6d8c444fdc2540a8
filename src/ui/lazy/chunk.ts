/**
 * A part of the app's code that the first frame does not need, loaded by import() on first use or when the page
 * is idle. The module, once there, is kept for synchronous use: a view built from it draws in the same animation
 * frame as the rest.
 */
export interface Chunk<M> {
  /** Starts the load unless it has started or succeeded; a failed load is tried again. */
  load(): Promise<M>;
  /** The module, or null until it has loaded. */
  loaded(): M | null;
  /** Calls `use` once with the module: at once if it has loaded, else when it does. */
  whenLoaded(use: (module: M) => void): void;
}

export function createChunk<M>(importer: () => Promise<M>): Chunk<M> {
  let module: M | null = null;
  let pending: Promise<M> | null = null;
  const waiting: ((module: M) => void)[] = [];
  return {
    load() {
      pending ??= importer().then(
        (loaded) => {
          module = loaded;
          for (const use of waiting.splice(0)) use(loaded);
          return loaded;
        },
        (error: unknown) => {
          pending = null;
          throw error;
        },
      );
      return pending;
    },
    loaded: () => module,
    whenLoaded(use) {
      if (module !== null) use(module);
      else waiting.push(use);
    },
  };
}

/** Loads every chunk in order, each after the one before: the page's idle time, after the first frame. */
export function preload(chunks: readonly Chunk<unknown>[]): Promise<void> {
  // A failure here is no one's to see yet: the view or button that needs the chunk tries again and says so.
  return chunks.reduce<Promise<void>>((before, chunk) => before.then(() => chunk.load().then(() => {}, () => {})), Promise.resolve());
}
