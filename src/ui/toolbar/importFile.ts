import type { Design } from '../../state/types';
import type { Notify } from './copyLink';
import { quotedFileName as quoted } from './fileName';
import type { ImportClient } from './importClient';
import { t } from '../../i18n/catalog';
import type { ImportProgressView } from './importProgress';
import { MAX_JSON_LENGTH } from '../../core/budgets';

/** What a chosen or dropped file leads to. */
export interface ImportTarget {
  readonly notify: Notify;
  /** Called only with a design that importJson accepted. */
  readonly load: (design: Design, fileName: string) => void;
}

/**
 * Reads one file as a "ripplet/1" design, in the import worker (with progress for a large file): it is loaded
 * only when the whole file is valid, else its message is shown.
 */
export async function importFile(file: File, target: ImportTarget, client: ImportClient, progress: ImportProgressView): Promise<void> {
  const failed = (why: string): void => target.notify('error', t('import.notOpened', { name: quoted(file.name), why }));
  if (file.size > MAX_JSON_LENGTH) {
    failed(t('import.tooLarge', { mb: Math.round((file.size / 2 ** 20) * 10) / 10, max: MAX_JSON_LENGTH / 2 ** 20 }));
    return;
  }
  progress.start(file);
  const result = await client.read(file, (step) => progress.update(file, step));
  progress.end(file);
  if (result.ok) target.load(result.design, file.name);
  else failed(result.error);
}
