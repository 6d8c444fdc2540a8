import type { ImportProgress } from './importClient';
import { t } from '../../i18n/catalog';
import { localDigits } from '../format/localNumber';

/** Files at least this large show their progress; smaller ones are read before anyone could look. */
export const PROGRESS_FROM_BYTES = 2 ** 20;

export interface ImportProgressView {
  start(file: File): void;
  update(file: File, progress: ImportProgress): void;
  end(file: File): void;
}

const megabytes = (bytes: number): string => localDigits((bytes / 2 ** 20).toFixed(1));

/** A progress bar beside Import JSON, named "Import progress", with what is being done in words. */
export function createImportProgress(after: HTMLElement): ImportProgressView {
  const doc = after.ownerDocument;
  const box = doc.createElement('span');
  box.className = 'toolbar-progress';
  box.hidden = true;
  const bar = doc.createElement('progress');
  bar.setAttribute('aria-label', t('toolbar.importProgress'));
  const text = doc.createElement('span');
  text.className = 'toolbar-progress-text';
  text.setAttribute('role', 'status');
  box.append(bar, text);
  after.after(box);
  let shown: File | null = null;

  return {
    start(file) {
      if (file.size < PROGRESS_FROM_BYTES) return;
      shown = file;
      box.hidden = false;
      bar.max = file.size;
      bar.value = 0;
      text.textContent = t('toolbar.reading', { file: file.name, loaded: '0', total: megabytes(file.size) });
    },
    update(file, progress) {
      if (file !== shown) return;
      if (progress.phase === 'reading') {
        bar.value = progress.loaded;
        text.textContent = t('toolbar.reading', { file: file.name, loaded: megabytes(progress.loaded), total: megabytes(progress.total) });
      } else {
        bar.removeAttribute('value');
        text.textContent = t('toolbar.checking', { file: file.name });
      }
    },
    end(file) {
      if (file !== shown) return;
      shown = null;
      box.hidden = true;
      text.textContent = '';
    },
  };
}
