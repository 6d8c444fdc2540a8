/** How long a download's blob URL stays valid: long enough for the browser to start reading it. */
const REVOKE_AFTER_MS = 60_000;

/** Saves a blob as a file named fileName, through a temporary <a download> and a blob URL. */
export function downloadBlob(doc: Document, blob: Blob, fileName: string): void {
  const url = URL.createObjectURL(blob);
  const link = doc.createElement('a');
  link.href = url;
  link.download = fileName;
  link.hidden = true;
  doc.body.append(link);
  link.click();
  link.remove();
  // Revoking at once can cancel the download in some browsers; the URL is freed a little later.
  setTimeout(() => URL.revokeObjectURL(url), REVOKE_AFTER_MS);
}

/** Saves text as a file with the given MIME type. */
export function downloadText(doc: Document, text: string, fileName: string, type: string): void {
  downloadBlob(doc, new Blob([text], { type }), fileName);
}
