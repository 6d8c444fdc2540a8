/**
 * Readers of the headers of the files Record video saves, written from the formats' specifications (Matroska's
 * EBML and GIF89a) rather than from the code that writes them, so that a test can check what a player sees.
 */

/** An EBML variable-length integer at `at`: its value (marker bit cleared), its length, and whether it is all ones ("unknown"). */
export function readVint(bytes: Uint8Array, at: number): { readonly value: number; readonly length: number; readonly unknown: boolean } {
  const first = bytes[at];
  if (first === undefined || first === 0) throw new RangeError(`no EBML number at byte ${at}`);
  const length = Math.clz32(first) - 23;
  if (at + length > bytes.length) throw new RangeError(`an EBML number at byte ${at} runs past the end`);
  let value = first & (0xff >> length);
  let ones = value === 0xff >> length;
  for (let i = 1; i < length; i++) {
    value = value * 256 + bytes[at + i]!;
    ones &&= bytes[at + i] === 0xff;
  }
  return { value, length, unknown: ones };
}

/** An element ID keeps its marker bits: 0x1A45DFA3 is the EBML header. */
function readId(bytes: Uint8Array, at: number): { readonly id: number; readonly length: number } {
  const { length } = readVint(bytes, at);
  let id = 0;
  for (let i = 0; i < length; i++) id = id * 256 + bytes[at + i]!;
  return { id, length };
}

const ID = {
  ebml: 0x1a45dfa3,
  docType: 0x4282,
  segment: 0x18538067,
  info: 0x1549a966,
  timecodeScale: 0x2ad7b1,
  duration: 0x4489,
  cluster: 0x1f43b675,
  timecode: 0xe7,
  simpleBlock: 0xa3,
  blockGroup: 0xa0,
  block: 0xa1,
} as const;

function readUint(bytes: Uint8Array, at: number, size: number): number {
  let value = 0;
  for (let i = 0; i < size; i++) value = value * 256 + bytes[at + i]!;
  return value;
}

function readFloat(bytes: Uint8Array, at: number, size: number): number {
  const view = new DataView(bytes.buffer, bytes.byteOffset + at, size);
  if (size === 4) return view.getFloat32(0);
  if (size === 8) return view.getFloat64(0);
  throw new RangeError(`a float of ${size} bytes at byte ${at}`);
}

export interface WebmHeader {
  readonly docType: string;
  /** Nanoseconds per tick of the file's timestamps (1,000,000 when the file leaves it out). */
  readonly timecodeScale: number;
  /** The Segment Info's Duration in ms, or null when there is none (MediaRecorder's own files). */
  readonly durationMs: number | null;
  /** The latest block timestamp in ms (cluster timecode plus the block's offset): how much media the file holds. */
  readonly lastBlockMs: number;
  readonly blocks: number;
}

/**
 * The EBML header's DocType, the Segment Info's TimecodeScale and Duration, and the blocks' timestamps of a WebM.
 * Master elements of unknown size (MediaRecorder writes its Segment and Clusters so) are read into, not skipped.
 */
export function readWebmHeader(bytes: Uint8Array): WebmHeader {
  const head = readId(bytes, 0);
  if (head.id !== ID.ebml) throw new RangeError('not an EBML file: it does not start with 1A 45 DF A3');
  const headSize = readVint(bytes, head.length);
  const headEnd = head.length + headSize.length + headSize.value;
  let docType = '';
  for (let at = head.length + headSize.length; at < headEnd; ) {
    const { id, length } = readId(bytes, at);
    const size = readVint(bytes, at + length);
    const data = at + length + size.length;
    if (id === ID.docType) docType = new TextDecoder().decode(bytes.subarray(data, data + size.value)).replace(/\0+$/, '');
    at = data + size.value;
  }
  let timecodeScale = 1_000_000;
  let duration: number | null = null;
  let clusterTime = 0;
  let lastTick = 0;
  let blocks = 0;
  let segmentSeen = false;
  const descend = new Set<number>([ID.segment, ID.cluster, ID.blockGroup]);
  for (let at = headEnd; at < bytes.length; ) {
    const { id, length } = readId(bytes, at);
    const size = readVint(bytes, at + length);
    const data = at + length + size.length;
    if (id === ID.segment) segmentSeen = true;
    if (descend.has(id)) {
      at = data;
      continue;
    }
    if (size.unknown) throw new RangeError(`element ${id.toString(16)} at byte ${at} has an unknown size`);
    if (data + size.value > bytes.length) throw new RangeError(`element ${id.toString(16)} at byte ${at} runs past the end`);
    if (id === ID.info) {
      for (let inner = data; inner < data + size.value; ) {
        const child = readId(bytes, inner);
        const childSize = readVint(bytes, inner + child.length);
        const childData = inner + child.length + childSize.length;
        if (child.id === ID.timecodeScale) timecodeScale = readUint(bytes, childData, childSize.value);
        if (child.id === ID.duration) duration = readFloat(bytes, childData, childSize.value);
        inner = childData + childSize.value;
      }
    } else if (id === ID.timecode) {
      clusterTime = readUint(bytes, data, size.value);
    } else if (id === ID.simpleBlock || id === ID.block) {
      const track = readVint(bytes, data);
      const offset = new DataView(bytes.buffer, bytes.byteOffset + data + track.length, 2).getInt16(0);
      lastTick = Math.max(lastTick, clusterTime + offset);
      blocks += 1;
    }
    at = data + size.value;
  }
  if (!segmentSeen) throw new RangeError('the file has no Segment');
  const ms = (ticks: number) => (ticks * timecodeScale) / 1e6;
  return { docType, timecodeScale, durationMs: duration === null ? null : ms(duration), lastBlockMs: ms(lastTick), blocks };
}

export interface GifHeader {
  readonly version: string;
  readonly width: number;
  readonly height: number;
  readonly frames: number;
  /** The frames' delays added up, in ms (the Graphic Control Extension counts hundredths). */
  readonly totalDelayMs: number;
  /** The NETSCAPE2.0 loop count (0: forever), or null when the file does not loop. */
  readonly loops: number | null;
}

/** Skips a run of data sub-blocks (each a length byte and that many bytes, ended by a zero length). */
function skipSubBlocks(bytes: Uint8Array, at: number): number {
  while (at < bytes.length && bytes[at] !== 0) at += bytes[at]! + 1;
  if (at >= bytes.length) throw new RangeError('a GIF block runs past the end');
  return at + 1;
}

/** A GIF's version, logical screen size and frames, by walking its blocks up to the trailer (0x3B). */
export function readGifHeader(bytes: Uint8Array): GifHeader {
  const version = new TextDecoder().decode(bytes.subarray(0, 6));
  if (!/^GIF8[79]a$/.test(version)) throw new RangeError('not a GIF: it does not start with GIF87a or GIF89a');
  const word = (at: number) => bytes[at]! | (bytes[at + 1]! << 8);
  const width = word(6);
  const height = word(8);
  const packed = bytes[10]!;
  let at = 13 + (packed & 0x80 ? 3 * 2 ** ((packed & 7) + 1) : 0);
  let frames = 0;
  let totalDelayMs = 0;
  let loops: number | null = null;
  for (;;) {
    const introducer = bytes[at];
    if (introducer === 0x3b) break;
    if (introducer === 0x21) {
      const label = bytes[at + 1];
      if (label === 0xf9) totalDelayMs += 10 * word(at + 4);
      if (label === 0xff && new TextDecoder().decode(bytes.subarray(at + 3, at + 14)) === 'NETSCAPE2.0') loops = word(at + 16);
      at = skipSubBlocks(bytes, at + 2);
    } else if (introducer === 0x2c) {
      const local = bytes[at + 9]!;
      at += 10 + (local & 0x80 ? 3 * 2 ** ((local & 7) + 1) : 0);
      // The LZW minimum code size, then the image data.
      at = skipSubBlocks(bytes, at + 1);
      frames += 1;
    } else {
      throw new RangeError(`a GIF block at byte ${at} starts with ${String(introducer)}, not 0x21, 0x2C or 0x3B`);
    }
  }
  return { version, width, height, frames, totalDelayMs, loops };
}
