/** What the user reads when a chunk of the app's code did not arrive: what is missing, why, and what to do. */
export function loadErrorText(what: string, error: unknown): string {
  const reason = error instanceof Error ? error.message : String(error);
  return `${what} could not be loaded (${reason}). Check the connection and reload the page.`;
}

/** Shows the message in place of the part that did not load, so that its region is never left blank. */
export function showLoadError(container: HTMLElement, text: string): void {
  let message = container.querySelector<HTMLElement>(':scope > .load-error');
  if (message === null) {
    message = container.ownerDocument.createElement('p');
    message.className = 'load-error';
    message.setAttribute('role', 'alert');
    container.append(message);
  }
  message.textContent = text;
}

/** Takes the message away once the part has arrived after all. */
export function clearLoadError(container: HTMLElement): void {
  container.querySelector(':scope > .load-error')?.remove();
}
