import { MAX_LESSON_LINK, MAX_LESSON_UNPACKED_BYTES } from '../../core/budgets';
import { clause } from '../messages';
import type { Result } from '../result';
import type { Lesson } from './lesson';
import { validateLesson } from './schema';
import { t } from '../../i18n/catalog';

/**
 * A whole lesson in a link, with no server: its JSON, compressed with CompressionStream('deflate-raw'), in base64url
 * (RFC 4648 §5, no padding). The link's lesson= key puts the codec's version in front (lessonKeys.ts: 1.…).
 */

const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';

export function toBase64Url(bytes: Uint8Array): string {
  let out = '';
  for (let i = 0; i < bytes.length; i += 3) {
    const n = (bytes[i]! << 16) | ((bytes[i + 1] ?? 0) << 8) | (bytes[i + 2] ?? 0);
    const chars = Math.min(4, Math.ceil(((bytes.length - i) * 8) / 6));
    for (let j = 0; j < chars; j++) out += ALPHABET[(n >> (18 - 6 * j)) & 63];
  }
  return out;
}

/** The bytes of base64url text, or null when it is not base64url (a character outside it, or a length no encoding has). */
export function fromBase64Url(text: string): Uint8Array | null {
  if (text.length % 4 === 1) return null;
  const out = new Uint8Array(Math.floor((text.length * 6) / 8));
  let bits = 0;
  let value = 0;
  let at = 0;
  for (const char of text) {
    const digit = ALPHABET.indexOf(char);
    if (digit < 0) return null;
    value = (value << 6) | digit;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out[at++] = (value >> bits) & 255;
    }
  }
  return out;
}

async function through(bytes: Uint8Array, stream: GenericTransformStream): Promise<Uint8Array> {
  const response = new Response(new Blob([bytes as BlobPart]).stream().pipeThrough(stream));
  return new Uint8Array(await response.arrayBuffer());
}

/** What a packed lesson decompresses to, read no further than `max` bytes: null past it (a deflate bomb, or a lesson too large). */
async function inflate(bytes: Uint8Array, max: number): Promise<Uint8Array | null> {
  const reader = new Blob([bytes as BlobPart]).stream().pipeThrough(new DecompressionStream('deflate-raw')).getReader();
  const parts: Uint8Array[] = [];
  let size = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    size += value.length;
    if (size > max) {
      await reader.cancel();
      return null;
    }
    parts.push(value);
  }
  const out = new Uint8Array(size);
  let at = 0;
  for (const part of parts) {
    out.set(part, at);
    at += part.length;
  }
  return out;
}

/** The lesson packed for a link (without the version prefix). */
export async function packLesson(lesson: Lesson): Promise<string> {
  const json = new TextEncoder().encode(JSON.stringify(lesson));
  return toBase64Url(await through(json, new CompressionStream('deflate-raw')));
}

/** The lesson a packed text holds, or what is wrong with it, in the words a damaged link deserves. */
export async function unpackLesson(text: string): Promise<Result<{ readonly lesson: Lesson }>> {
  if (text.length > MAX_LESSON_LINK) return { ok: false, error: t('errors.lesson.tooLong', { length: String(text.length), max: String(MAX_LESSON_LINK) }) };
  const bytes = fromBase64Url(text);
  if (bytes === null) return { ok: false, error: t('errors.lesson.notBase64') };
  let json: string;
  try {
    const inflated = await inflate(bytes, MAX_LESSON_UNPACKED_BYTES);
    if (inflated === null) return { ok: false, error: t('errors.lesson.tooBig', { max: String(MAX_LESSON_UNPACKED_BYTES) }) };
    json = new TextDecoder('utf-8', { fatal: true }).decode(inflated);
  } catch {
    return { ok: false, error: t('errors.lesson.noInflate') };
  }
  let value: unknown;
  try {
    value = JSON.parse(json);
  } catch {
    return { ok: false, error: t('errors.lesson.notJson') };
  }
  const lesson = validateLesson(value);
  return lesson.ok ? lesson : { ok: false, error: t('errors.lesson.invalid', { error: clause(lesson.error) }) };
}
