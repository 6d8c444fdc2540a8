/** The encoding a byte-order mark names, and the mark's length; UTF-8 without a mark otherwise. */
export function encodingOf(bytes: Uint8Array): { readonly label: 'utf-8' | 'utf-16le' | 'utf-16be'; readonly skip: number } {
  if (bytes[0] === 0xef && bytes[1] === 0xbb && bytes[2] === 0xbf) return { label: 'utf-8', skip: 3 };
  if (bytes[0] === 0xff && bytes[1] === 0xfe) return { label: 'utf-16le', skip: 2 };
  if (bytes[0] === 0xfe && bytes[1] === 0xff) return { label: 'utf-16be', skip: 2 };
  return { label: 'utf-8', skip: 0 };
}

/** A streaming decoder for a file whose first bytes are `head`: UTF-16 files saved by editors on Windows decode too. */
export function decoderFor(head: Uint8Array): TextDecoder {
  return new TextDecoder(encodingOf(head).label);
}

/** A file's text in the encoding its byte-order mark names (the mark itself left out). */
export async function fileText(file: Blob): Promise<string> {
  const bytes = new Uint8Array(await file.arrayBuffer());
  return decoderFor(bytes).decode(bytes);
}
