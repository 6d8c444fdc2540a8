import { describe, expect, it } from 'vitest';
import { encodingOf, fileText } from '../../../../src/ui/toolbar/fileText';

const utf16le = (text: string): number[] => [...text].flatMap((c) => [c.charCodeAt(0) & 0xff, c.charCodeAt(0) >> 8]);
const utf16be = (text: string): number[] => [...text].flatMap((c) => [c.charCodeAt(0) >> 8, c.charCodeAt(0) & 0xff]);

describe('fileText', () => {
  it('decodes UTF-16 files by their byte-order mark, and leaves the mark out', async () => {
    const json = '{"a":"π"}';
    expect(await fileText(new Blob([new Uint8Array([0xff, 0xfe, ...utf16le(json)])]))).toBe(json);
    expect(await fileText(new Blob([new Uint8Array([0xfe, 0xff, ...utf16be(json)])]))).toBe(json);
  });

  it('reads UTF-8 with or without a mark', async () => {
    const bytes = new TextEncoder().encode('{"h":0.5}');
    expect(await fileText(new Blob([new Uint8Array([0xef, 0xbb, 0xbf]), bytes]))).toBe('{"h":0.5}');
    expect(await fileText(new Blob([bytes]))).toBe('{"h":0.5}');
  });

  it('names the encoding of each mark', () => {
    expect(encodingOf(new Uint8Array([0xff, 0xfe, 0x7b, 0]))).toEqual({ label: 'utf-16le', skip: 2 });
    expect(encodingOf(new Uint8Array([0x7b]))).toEqual({ label: 'utf-8', skip: 0 });
    expect(encodingOf(new Uint8Array([]))).toEqual({ label: 'utf-8', skip: 0 });
  });
});
