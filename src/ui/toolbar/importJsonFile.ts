import { MAX_JSON_LENGTH } from '../../state/json';
import type { Design } from '../../state/types';
import type { Notify } from './copyLink';
import { createImportClient, type ImportClient } from './importClient';
import { createImportProgress, type ImportProgressView } from './importProgress';

/** What a chosen or dropped file leads to. */
export interface ImportTarget {
  readonly notify: Notify;
  /** Called only with a design that importJson accepted. */
  readonly load: (design: Design, fileName: string) => void;
}

const quoted = (name: string): string => `'${name.length > 60 ? `${name.slice(0, 60)}…` : name}'`;

/**
 * Reads one file as a "ripplet/1" design, in the import worker (with progress for a large file): it is loaded
 * only when the whole file is valid, else its message is shown.
 */
export async function importFile(file: File, target: ImportTarget, client: ImportClient, progress: ImportProgressView): Promise<void> {
  const failed = (why: string): void => target.notify('error', `The file ${quoted(file.name)} was not opened: ${why}`);
  if (file.size > MAX_JSON_LENGTH) {
    failed(`it is ${(file.size / 2 ** 20).toFixed(1)} MB; at most ${MAX_JSON_LENGTH / 2 ** 20} MB`);
    return;
  }
  progress.start(file);
  const result = await client.read(file, (step) => progress.update(file, step));
  progress.end(file);
  if (result.ok) target.load(result.design, file.name);
  else failed(result.error);
}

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
  const client = createImportClient();
  const progress = createImportProgress(input);
  const open = (file: File): void => void importFile(file, target, client, progress);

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
    if (files.length > 1) target.notify('warning', `Only one file can be opened at a time; opening ${quoted(file.name)}`);
    if (!/\.json$/i.test(file.name) && file.type !== 'application/json') {
      target.notify('error', `The file ${quoted(file.name)} was not opened: only "ripplet/1" .json files can be dropped here`);
      return;
    }
    open(file);
  });
}
