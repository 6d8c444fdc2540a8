import { describe, expect, it } from 'vitest';
import { readGifHeader, readVint, readWebmHeader } from '../../e2e/mediaHeaders';

/** An EBML element, written by hand: its ID bytes, a size (one byte with the marker, or the 8-byte unknown), its data. */
function element(id: readonly number[], data: readonly number[], unknownSize = false): number[] {
  if (unknownSize) return [...id, 0x01, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, ...data];
  if (data.length >= 0x7f) throw new Error('the test writes one-byte sizes');
  return [...id, 0x80 | data.length, ...data];
}

const float64 = (value: number): number[] => {
  const view = new DataView(new ArrayBuffer(8));
  view.setFloat64(0, value);
  return [...new Uint8Array(view.buffer)];
};
const float32 = (value: number): number[] => {
  const view = new DataView(new ArrayBuffer(4));
  view.setFloat32(0, value);
  return [...new Uint8Array(view.buffer)];
};

const EBML = [0x1a, 0x45, 0xdf, 0xa3];
const DOC_TYPE = [0x42, 0x82];
const SEGMENT = [0x18, 0x53, 0x80, 0x67];
const INFO = [0x15, 0x49, 0xa9, 0x66];
const SCALE = [0x2a, 0xd7, 0xb1];
const DURATION = [0x44, 0x89];
const CLUSTER = [0x1f, 0x43, 0xb6, 0x75];
const TIMECODE = [0xe7];
const SIMPLE_BLOCK = [0xa3];
const TRACKS = [0x16, 0x54, 0xae, 0x6b];

const header = element(EBML, element(DOC_TYPE, [...'webm'].map((c) => c.charCodeAt(0))));
/** A block of track 1 at `offset` ticks after its cluster (a signed 16-bit number), then flags and a byte of "frame". */
const block = (offset: number) => element(SIMPLE_BLOCK, [0x81, (offset >> 8) & 0xff, offset & 0xff, 0x80, 0x00]);

describe('readVint', () => {
  it('reads EBML numbers of one to eight bytes and knows the all-ones "unknown" size', () => {
    expect(readVint(Uint8Array.of(0x81), 0)).toEqual({ value: 1, length: 1, unknown: false });
    expect(readVint(Uint8Array.of(0x40, 0x02), 0)).toEqual({ value: 2, length: 2, unknown: false });
    expect(readVint(Uint8Array.of(0x10, 0x00, 0x01, 0x00), 0)).toEqual({ value: 256, length: 4, unknown: false });
    expect(readVint(Uint8Array.of(0xff), 0).unknown).toBe(true);
    expect(readVint(Uint8Array.of(0x01, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff), 0)).toMatchObject({ length: 8, unknown: true });
    expect(() => readVint(Uint8Array.of(0x00), 0)).toThrow(RangeError);
    expect(() => readVint(Uint8Array.of(0x40), 0)).toThrow(/past the end/);
  });
});

describe('readWebmHeader', () => {
  it('reads the DocType, TimecodeScale and an 8-byte Duration, and the blocks through unknown-size Segment and Clusters', () => {
    const info = element(INFO, [...element(SCALE, [0x0f, 0x42, 0x40]), ...element(DURATION, float64(4000.5))]);
    const tracks = element(TRACKS, [0xae, 0x80]);
    const cluster1 = element(CLUSTER, [...element(TIMECODE, [0x00]), ...block(0), ...block(83)], true);
    // Cluster 2 at 2000 ticks (0x07D0) with blocks at +0 and +1917 (0x077D): the last at 3917 ms.
    const cluster2 = element(CLUSTER, [...element(TIMECODE, [0x07, 0xd0]), ...block(0), ...block(1917)], true);
    const bytes = Uint8Array.from([...header, ...element(SEGMENT, [...info, ...tracks, ...cluster1, ...cluster2], true)]);
    expect(readWebmHeader(bytes)).toEqual({ docType: 'webm', timecodeScale: 1_000_000, durationMs: 4000.5, lastBlockMs: 3917, blocks: 4 });
  });

  it('scales ticks by TimecodeScale (here 1 ms = 10 ticks) and reads a 4-byte Duration', () => {
    const info = element(INFO, [...element(SCALE, [0x01, 0x86, 0xa0]), ...element(DURATION, float32(25))]);
    const cluster = element(CLUSTER, [...element(TIMECODE, [0x0a]), ...block(10)]);
    const header4 = readWebmHeader(Uint8Array.from([...header, ...element(SEGMENT, [...info, ...cluster])]));
    expect(header4.durationMs).toBeCloseTo(2.5, 12);
    expect(header4.lastBlockMs).toBeCloseTo(2, 12);
  });

  it('gives a null Duration when the Info has none, as MediaRecorder writes it, and the default scale', () => {
    const info = element(INFO, [0x4d, 0x80, 0x81, 0x41]);
    const result = readWebmHeader(Uint8Array.from([...header, ...element(SEGMENT, [...info, ...element(CLUSTER, [...element(TIMECODE, [0x05]), ...block(-2)])], true)]));
    expect(result).toMatchObject({ durationMs: null, timecodeScale: 1_000_000, lastBlockMs: 3, blocks: 1 });
  });

  it('refuses what is not a WebM: another magic number, no Segment, or an element past the end', () => {
    expect(() => readWebmHeader(Uint8Array.of(0x47, 0x49, 0x46, 0x38, 0x80))).toThrow(/not an EBML file/);
    expect(() => readWebmHeader(Uint8Array.from(header))).toThrow(/no Segment/);
    const cut = [...header, ...element(SEGMENT, element(INFO, element(DURATION, float64(1))), true)].slice(0, -3);
    expect(() => readWebmHeader(Uint8Array.from(cut))).toThrow(/past the end/);
  });
});

/** A GIF89a written by hand: a logical screen, an optional global colour table of 2 colours, blocks, the trailer. */
function gif(width: number, height: number, blocks: readonly number[], globalTable = true): Uint8Array {
  const screen = [width & 0xff, width >> 8, height & 0xff, height >> 8, globalTable ? 0x80 : 0x00, 0, 0];
  const table = globalTable ? [0, 0, 0, 255, 255, 255] : [];
  return Uint8Array.from([...'GIF89a'].map((c) => c.charCodeAt(0)).concat(screen, table, blocks, [0x3b]));
}
const loop = [0x21, 0xff, 0x0b, ...[...'NETSCAPE2.0'].map((c) => c.charCodeAt(0)), 0x03, 0x01, 0x00, 0x00, 0x00];
/** A Graphic Control Extension with a delay in hundredths. */
const control = (hundredths: number) => [0x21, 0xf9, 0x04, 0x00, hundredths & 0xff, hundredths >> 8, 0x00, 0x00];
/** A 1 × 1 image; with a local table of 4 colours when asked; LZW data in two sub-blocks. */
const image = (local = false) => [0x2c, 0, 0, 0, 0, 1, 0, 1, 0, local ? 0x81 : 0x00, ...(local ? new Array<number>(12).fill(7) : []), 0x02, 0x02, 0x44, 0x01, 0x01, 0x00, 0x00];

describe('readGifHeader', () => {
  it('reads the version and logical screen size, counts frames with local tables and sums the delays', () => {
    const bytes = gif(640, 360, [...loop, ...control(8), ...image(true), ...control(9), ...image(), ...control(250), ...image(true)]);
    expect(readGifHeader(bytes)).toEqual({ version: 'GIF89a', width: 640, height: 360, frames: 3, totalDelayMs: 2670, loops: 0 });
  });

  it('reads a file without a global table or a loop, and a comment extension between frames', () => {
    const comment = [0x21, 0xfe, 0x03, 0x61, 0x62, 0x63, 0x00];
    expect(readGifHeader(gif(300, 2, [...image(true), ...comment, ...image(true)], false))).toEqual({ version: 'GIF89a', width: 300, height: 2, frames: 2, totalDelayMs: 0, loops: null });
  });

  it('refuses what is not a GIF or ends before its trailer', () => {
    expect(() => readGifHeader(Uint8Array.of(0x1a, 0x45, 0xdf, 0xa3, 0, 0, 0, 0, 0, 0, 0, 0, 0))).toThrow(/not a GIF/);
    const cut = gif(4, 4, image()).slice(0, -4);
    expect(() => readGifHeader(cut)).toThrow(RangeError);
  });
});
