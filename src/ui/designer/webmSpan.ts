/**
 * How long the media in a WebM from MediaRecorder runs: its last block's timestamp plus one frame. The browser
 * counts timestamps from its own first frame, which a busy machine makes hundreds of milliseconds later than any
 * time the page can see, so the duration written into the file is read from the file.
 */

const SEGMENT = 0x18538067;
const CLUSTER = 0x1f43b675;
const BLOCK_GROUP = 0xa0;
const INFO = 0x1549a966;
const TIMECODE_SCALE = 0x2ad7b1;
const TIMECODE = 0xe7;
const SIMPLE_BLOCK = 0xa3;
const BLOCK = 0xa1;
/** The elements read into rather than skipped (MediaRecorder writes Segment and Clusters with unknown sizes). */
const MASTERS = new Set([SEGMENT, CLUSTER, BLOCK_GROUP]);

/** An EBML number's length from its first byte, or 0 when that byte cannot start one. */
const lengthOf = (first: number): number => (first === 0 ? 0 : Math.clz32(first) - 23);

/** An unsigned number of `length` bytes; an EBML size (`keepMarker` false) loses its length marker. */
function number(bytes: Uint8Array, at: number, length: number, keepMarker: boolean): number {
  let value = keepMarker ? bytes[at]! : bytes[at]! & (0xff >> length);
  for (let i = 1; i < length; i++) value = value * 256 + bytes[at + i]!;
  return value;
}

/** The last block's time in ms and the number of blocks, or null when the bytes are not a WebM that reads. */
export function webmBlockSpan(bytes: Uint8Array): { readonly lastMs: number; readonly blocks: number } | null {
  let scale = 1_000_000;
  let cluster = 0;
  let last = 0;
  let blocks = 0;
  let at = 0;
  while (at < bytes.length) {
    const idLength = lengthOf(bytes[at]!);
    const sizeAt = at + idLength;
    if (idLength === 0 || sizeAt >= bytes.length) return null;
    const sizeLength = lengthOf(bytes[sizeAt]!);
    const data = sizeAt + sizeLength;
    if (sizeLength === 0 || data > bytes.length) return null;
    const id = number(bytes, at, idLength, true);
    const size = number(bytes, sizeAt, sizeLength, false);
    if (MASTERS.has(id) || id === INFO) {
      at = data;
      continue;
    }
    if (data + size > bytes.length) break;
    if (id === TIMECODE_SCALE) scale = number(bytes, data, size, true);
    else if (id === TIMECODE) cluster = size === 0 ? 0 : number(bytes, data, size, true);
    else if ((id === SIMPLE_BLOCK || id === BLOCK) && size >= 4) {
      const track = lengthOf(bytes[data]!);
      const offset = (bytes[data + track]! << 24) >> 16 | bytes[data + track + 1]!;
      last = Math.max(last, cluster + offset);
      blocks += 1;
    }
    at = data + size;
  }
  return blocks === 0 ? null : { lastMs: (last * scale) / 1e6, blocks };
}

/** The media's length in ms: to its last frame, and that frame's share (the mean gap between frames). */
export function webmMediaLength(bytes: Uint8Array, frameMs: number): number | null {
  const span = webmBlockSpan(bytes);
  if (span === null) return null;
  const gap = span.blocks > 1 ? span.lastMs / (span.blocks - 1) : frameMs;
  return span.lastMs + Math.min(gap, frameMs * 4);
}
