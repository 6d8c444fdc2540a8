import { describe, expect, it } from 'vitest';
import { webmBlockSpan, webmMediaLength } from '../../../../src/ui/designer/webmSpan';

/** An EBML element by hand: ID bytes, a one-byte size (or the 8-byte "unknown"), data. */
const element = (id: readonly number[], data: readonly number[], unknown = false): number[] =>
  unknown ? [...id, 0x01, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, ...data] : [...id, 0x80 | data.length, ...data];
const block = (offset: number) => element([0xa3], [0x81, (offset >> 8) & 0xff, offset & 0xff, 0x80, 0x00]);
const header = element([0x1a, 0x45, 0xdf, 0xa3], element([0x42, 0x82], [0x77, 0x65, 0x62, 0x6d]));
const segment = (data: readonly number[]) => Uint8Array.from([...header, ...element([0x18, 0x53, 0x80, 0x67], data, true)]);
const cluster = (time: readonly number[], ...blocks: number[][]) => element([0x1f, 0x43, 0xb6, 0x75], [...element([0xe7], time), ...blocks.flat()], true);

describe('webmBlockSpan', () => {
  it('finds the latest block through unknown-size clusters, counting negative offsets', () => {
    // Blocks at 0, 100, 1000 − 5 and 1000 + 300 ms.
    const bytes = segment([...cluster([0x00], block(0), block(100)), ...cluster([0x03, 0xe8], block(-5), block(300))]);
    expect(webmBlockSpan(bytes)).toEqual({ lastMs: 1300, blocks: 4 });
    // The mean gap (1300 / 3 ms) is the last frame's share.
    expect(webmMediaLength(bytes, 200)).toBeCloseTo(1300 + 1300 / 3, 9);
  });

  it('scales by the Info’s TimecodeScale and caps the last frame at four frames', () => {
    const info = element([0x15, 0x49, 0xa9, 0x66], element([0x2a, 0xd7, 0xb1], [0x07, 0xa1, 0x20]));
    const bytes = segment([...info, ...cluster([0x0a], block(0), block(90))]);
    // 500,000 ns a tick: block 100 is at 50 ms.
    expect(webmBlockSpan(bytes)).toEqual({ lastMs: 50, blocks: 2 });
    expect(webmMediaLength(bytes, 10)).toBe(90);
  });

  it('gives null for bytes with no blocks or that do not read', () => {
    expect(webmBlockSpan(segment([]))).toBeNull();
    expect(webmBlockSpan(Uint8Array.of(0x00, 0x01))).toBeNull();
    expect(webmMediaLength(Uint8Array.of(), 80)).toBeNull();
  });
});
