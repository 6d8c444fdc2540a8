import { MAX_POOLED_BUFFERS, MAX_POOLED_BYTES } from '../core/budgets';

/**
 * Float64Array memory the worker may reuse: result buffers that the main thread has handed back
 * (RecycleRequest) and its own scratch. Bounded, so that handing back too much never grows memory.
 */
export interface BufferPool {
  /** A Float64Array of exactly `length` entries (stale contents) on a pooled buffer, or a new one. */
  take(length: number): Float64Array;
  /** Returns memory to the pool; detached, shared or excess buffers are dropped. */
  give(buffer: ArrayBuffer): void;
  readonly size: number;
}

/** A pool of at most `maxBuffers` buffers and `maxBytes` bytes; a buffer is reused for lengths from half its size up. */
export function createBufferPool(maxBuffers = MAX_POOLED_BUFFERS, maxBytes = MAX_POOLED_BYTES): BufferPool {
  const buffers: ArrayBuffer[] = [];
  let bytes = 0;
  return {
    take(length) {
      const need = 8 * length;
      let best = -1;
      for (let i = 0; i < buffers.length; i++) {
        const size = buffers[i]!.byteLength;
        if (size >= need && size <= 2 * need && (best < 0 || size < buffers[best]!.byteLength)) best = i;
      }
      if (best < 0) return new Float64Array(length);
      const [buffer] = buffers.splice(best, 1);
      bytes -= buffer!.byteLength;
      return new Float64Array(buffer!, 0, length);
    },
    give(buffer) {
      if (!(buffer instanceof ArrayBuffer) || buffer.byteLength === 0 || buffers.includes(buffer)) return;
      if (buffers.length >= maxBuffers || bytes + buffer.byteLength > maxBytes) return;
      buffers.push(buffer);
      bytes += buffer.byteLength;
    },
    get size() {
      return buffers.length;
    },
  };
}
