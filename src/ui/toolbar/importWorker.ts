/// <reference lib="webworker" />
import { importJson } from '../../state/json';
import { decoderFor } from './fileText';
import type { ImportRequest, ImportResponse } from './importProtocol';
import { t } from '../../i18n/catalog';
import { activateLocale } from '../../i18n/locales';
import { MAX_JSON_LENGTH } from '../../core/budgets';

// Reads, parses and checks an imported file away from the page, so that a 50 MB file never blocks a frame.
const scope = self as unknown as DedicatedWorkerGlobalScope;
const post = (response: ImportResponse): void => scope.postMessage(response);

/** The file's text, read in chunks with a progress message about every 2 MB. */
async function readText(id: number, file: File): Promise<string> {
  const reader = file.stream().getReader();
  let decoder: TextDecoder | null = null;
  const parts: string[] = [];
  let loaded = 0;
  let told = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    loaded += value.byteLength;
    // The byte-order mark, if any, is in the first chunk: a UTF-16 file decodes as UTF-16.
    decoder ??= decoderFor(value);
    parts.push(decoder.decode(value, { stream: true }));
    if (loaded - told >= 2 ** 21) {
      told = loaded;
      post({ id, type: 'progress', phase: 'reading', loaded, total: file.size });
    }
  }
  if (decoder !== null) parts.push(decoder.decode());
  return parts.join('');
}

/** A worker starts with no catalog: the page's is loaded on the first request (the checks' messages come from it). */
let catalog: Promise<void> | null = null;

scope.onmessage = async (event: MessageEvent<ImportRequest>) => {
  const { id, file, locale } = event.data;
  catalog ??= activateLocale(locale).catch(() => activateLocale('en'));
  await catalog;
  let text: string;
  try {
    text = file.size > MAX_JSON_LENGTH ? '' : await readText(id, file);
  } catch {
    post({ id, type: 'done', result: { ok: false, error: t('import.unreadable') } });
    return;
  }
  post({ id, type: 'progress', phase: 'checking' });
  post({ id, type: 'done', result: file.size > MAX_JSON_LENGTH ? { ok: false, error: t('import.tooLarge', { mb: Math.ceil(file.size / 2 ** 20), max: MAX_JSON_LENGTH / 2 ** 20 }) } : importJson(text) });
};
