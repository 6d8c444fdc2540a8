import type { ImportProgress } from './importClient';

/** Files at least this large show their progress; smaller ones are read before anyone could look. */
export const PROGRESS_FROM_BYTES = 2 ** 20;

export interface ImportProgressView {
  start(file: File): void;
  update(file: File, progress: ImportProgress): void;
  end(file: File): void;
}

const megabytes = (bytes: number): string => (bytes / 2 ** 20).toFixed(1);

/** A progress bar beside Import JSON, named "Import progress", with what is being done in words. */
export function createImportProgress(after: HTMLElement): ImportProgressView {
  const doc = after.ownerDocument;
  const box = doc.createElement('span');
  box.className = 'toolbar-progress';
  box.hidden = true;
  const bar = doc.createElement('progress');
  bar.setAttribute('aria-label', 'Import progress');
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
      text.textContent = `Reading ${file.name}: 0 of ${megabytes(file.size)} MB`;
    },
    update(file, progress) {
      if (file !== shown) return;
      if (progress.phase === 'reading') {
        bar.value = progress.loaded;
        text.textContent = `Reading ${file.name}: ${megabytes(progress.loaded)} of ${megabytes(progress.total)} MB`;
      } else {
        bar.removeAttribute('value');
        text.textContent = `Checking ${file.name} …`;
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
