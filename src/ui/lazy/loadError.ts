import { t } from '../../i18n/catalog';
/** What the user reads when a chunk of the app's code did not arrive: what is missing, why, and what to do. */
export function loadErrorText(what: string, error: unknown): string {
  const reason = error instanceof Error ? error.message : String(error);
  return t('layout.loadError', { what, reason });
}

/**
 * Shows the message in place of the part that did not load, so that its region is never left blank, with a Reload
 * button: a part that failed once (a deploy replaced the build, the network dropped) comes with a fresh page.
 */
export function showLoadError(container: HTMLElement, text: string): void {
  let message = container.querySelector<HTMLElement>(':scope > .load-error');
  if (message === null) {
    const doc = container.ownerDocument;
    message = doc.createElement('p');
    message.className = 'load-error';
    message.setAttribute('role', 'alert');
    const words = doc.createElement('span');
    const reload = doc.createElement('button');
    reload.type = 'button';
    reload.className = 'load-error-reload';
    reload.textContent = t('layout.reload');
    reload.addEventListener('click', () => doc.defaultView?.location.reload());
    message.append(words, ' ', reload);
    container.append(message);
  }
  message.querySelector('span')!.textContent = text;
}

/** Takes the message away once the part has arrived after all. */
export function clearLoadError(container: HTMLElement): void {
  container.querySelector(':scope > .load-error')?.remove();
}
