import fc from 'fast-check';
import { deflateRawSync, inflateRawSync } from 'node:zlib';
import { MAX_LESSON_LINK, MAX_LESSON_UNPACKED_BYTES } from '../../../../src/core/budgets';
import { describe, expect, test } from 'vitest';
import { BUILTIN_LESSONS } from '../../../../src/state/course/builtin/index';
import { fromBase64Url, packLesson, toBase64Url, unpackLesson } from '../../../../src/state/course/codec';
import { LESSON_FORMAT, type CheckSpec, type Lesson } from '../../../../src/state/course/lesson';
import { lessonKey } from '../../../../src/state/course/lessonKeys';

const STATES = ['family=pitolli&h=0.5&N=2&M=3', 'fig=pitolli-4', 'family=bspline&N=3&M=2&closed=0&pts=0,0;1,1;2,0;3,1', 'fig=gpp-1&present=1'];
const checks = fc.constantFrom<CheckSpec>(
  { check: 'curve-convex' },
  { check: 'phi-smooth', args: { r: 1 } },
  { check: 'param-range', args: { param: 'h', min: 0.25, max: 0.5 } },
  { check: 'line-crossings', args: { max: 2 } },
);
const text = fc.string({ maxLength: 60, unit: 'grapheme' });
const lessons: fc.Arbitrary<Lesson> = fc.record({
  format: fc.constant(LESSON_FORMAT),
  title: text,
  steps: fc.array(
    fc.record({
      title: text,
      text,
      state: fc.constantFrom(...STATES),
      task: fc.option(fc.record({ text, checks: fc.array(checks, { minLength: 1, maxLength: 3 }), hints: fc.array(text, { maxLength: 3 }) }), { nil: undefined }),
    }).map(({ task, ...rest }) => (task === undefined ? rest : { ...rest, task })),
    { minLength: 1, maxLength: 6 },
  ),
});

describe('the lesson link codec', () => {
  test('base64url round-trips any bytes, in the URL-safe alphabet without padding', () => {
    fc.assert(fc.property(fc.uint8Array({ maxLength: 200 }), (bytes) => {
      const text = toBase64Url(bytes);
      expect(text).toMatch(/^[A-Za-z0-9_-]*$/);
      expect(text.length).toBe(Math.ceil((bytes.length * 8) / 6));
      expect(fromBase64Url(text)).toEqual(bytes);
    }));
    // RFC 4648 §10's test vector, in the URL-safe alphabet.
    expect(toBase64Url(new TextEncoder().encode('foobar'))).toBe('Zm9vYmFy');
    expect(toBase64Url(Uint8Array.of(0xfb, 0xff))).toBe('-_8');
  });

  test('a lesson packs and unpacks to the same lesson, and lesson= reads what it writes', async () => {
    await fc.assert(fc.asyncProperty(lessons, async (lesson) => {
      const packed = await packLesson(lesson);
      expect(await unpackLesson(packed)).toEqual({ ok: true, lesson });
      // zlib's raw inflate and Node's base64url read it too: the link is plain deflate-raw in RFC 4648 §5.
      expect(JSON.parse(inflateRawSync(Buffer.from(packed, 'base64url')).toString('utf8'))).toEqual(lesson);
      const written = lessonKey.write({ kind: 'packed', text: packed });
      expect(lessonKey.read(written)).toEqual({ ok: true, value: { kind: 'packed', text: packed } });
    }), { numRuns: 40 });
  });

  test('packing compresses a built-in lesson', async () => {
    const lesson = BUILTIN_LESSONS['h-and-phi'];
    expect((await packLesson(lesson)).length).toBeLessThan(JSON.stringify(lesson).length);
  });

  test('a damaged pack is refused with what is wrong', async () => {
    const packed = await packLesson(BUILTIN_LESSONS['dilation-smoothness']);
    const cases: [string, RegExp][] = [
      [packed.slice(0, packed.length - 9), /base64url|does not decompress|not JSON|not valid/],
      [packed.slice(0, packed.length - 8), /does not decompress|not JSON|not valid/],
      ['A', /not base64url/],
      ['AAAAAAAA', /does not decompress/],
      [toBase64Url(new Uint8Array([1, 2, 3, 4])), /does not decompress/],
    ];
    for (const [text, message] of cases) {
      const read = await unpackLesson(text);
      expect(read.ok).toBe(false);
      if (!read.ok) expect(read.error).toMatch(message);
    }
    expect(lessonKey.read('1.abc$def')).toMatchObject({ ok: false, error: expect.stringMatching(/base64url/) });
    expect(lessonKey.read('no-such-lesson')).toMatchObject({ ok: false, error: expect.stringMatching(/built-in lesson/) });
  });

  test('a pack that unpacks past the cap is refused without reading it all; one just under it unpacks', async () => {
    const json = (pad: number): string => `{"format":"${LESSON_FORMAT}","title":"t","steps":[{"title":"a","text":"b","state":"fig=pitolli-4"}]${' '.repeat(pad)}}`;
    const packed = (text: string): string => deflateRawSync(Buffer.from(text, 'utf8')).toString('base64url');
    const base = json(0).length;
    const bomb = await unpackLesson(packed(json(MAX_LESSON_UNPACKED_BYTES - base + 1)));
    expect(bomb).toEqual({ ok: false, error: `the packed lesson unpacks to more than ${MAX_LESSON_UNPACKED_BYTES} bytes` });
    const under = await unpackLesson(packed(json(MAX_LESSON_UNPACKED_BYTES - base)));
    expect(under).toMatchObject({ ok: true, lesson: { title: 't' } });
    expect(await unpackLesson('A'.repeat(MAX_LESSON_LINK + 1))).toMatchObject({ ok: false, error: expect.stringMatching(/at most 16000/) });
  });
});
