import { quotedFileName as quoted } from './fileName';
import type { ImportClient } from './importClient';
import type { ImportTarget } from './importFile';
import { createImportProgress } from './importProgress';
import { fileToolsChunk } from '../lazy/chunks';
import { withChunk } from '../lazy/withChunk';
import { t } from '../../i18n/catalog';

function holdsFiles(event: DragEvent): boolean {
  return event.dataTransfer?.types.includes('Files') ?? false;
}

/**
 * The Import JSON button's file picker (a hidden file input) and a drop target covering the page:
 * a .json file dropped anywhere is imported; any other dropped file is refused with a message.
 */
export function createJsonImport(button: HTMLButtonElement, page: Window, target: ImportTarget): void {
  const doc = button.ownerDocument;
  const input = doc.createElement('input');
  input.type = 'file';
  input.accept = '.json,application/json';
  input.hidden = true;
  input.tabIndex = -1;
  input.setAttribute('aria-hidden', 'true');
  button.after(input);
  const progress = createImportProgress(input);
  // The reading of the file arrives after the first frame (fileTools.ts); a file chosen before then waits for it.
  let client: ImportClient | null = null;
  const open = (file: File): void =>
    withChunk(fileToolsChunk, t('toolbar.fileNotOpened.import', { file: quoted(file.name) }), (text) => target.notify('error', text), ({ importFile, createImportClient }) => {
      client ??= createImportClient();
      void importFile(file, target, client, progress);
    });

  button.addEventListener('click', () => input.click());
  input.addEventListener('change', () => {
    const file = input.files?.[0];
    // Cleared, so that choosing the same file again is a change too.
    input.value = '';
    if (file !== undefined) open(file);
  });

  page.addEventListener('dragover', (event) => {
    if (!holdsFiles(event)) return;
    event.preventDefault();
    if (event.dataTransfer) event.dataTransfer.dropEffect = 'copy';
  });
  page.addEventListener('drop', (event) => {
    if (!holdsFiles(event)) return;
    event.preventDefault();
    const files = [...(event.dataTransfer?.files ?? [])];
    const file = files[0];
    if (file === undefined) return;
    if (files.length > 1) target.notify('warning', t('toolbar.oneFile', { file: quoted(file.name) }));
    if (!/\.json$/i.test(file.name) && file.type !== 'application/json') {
      target.notify('error', t('toolbar.fileNotOpened.type', { file: quoted(file.name) }));
      return;
    }
    open(file);
  });
}
