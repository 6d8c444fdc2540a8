/** A piece of text with the TeX-like marks of the papers' captions resolved: `_{…}` or `_x` below, `^{…}` or `^x` above. */
export interface ScriptPiece {
  readonly text: string;
  readonly position: 'base' | 'sub' | 'sup';
}

const MARK = /([_^])(\{([^{}]*)\}|([^\s{}]))/g;

/** Splits "Φ^B_{3,4} on [0, 4]" into base text, a superscript B and a subscript 3,4. */
export function scriptPieces(text: string): ScriptPiece[] {
  const pieces: ScriptPiece[] = [];
  let at = 0;
  for (const match of text.matchAll(MARK)) {
    if (match.index > at) pieces.push({ text: text.slice(at, match.index), position: 'base' });
    pieces.push({ text: match[3] ?? match[4]!, position: match[1] === '_' ? 'sub' : 'sup' });
    at = match.index + match[0].length;
  }
  if (at < text.length) pieces.push({ text: text.slice(at), position: 'base' });
  return pieces;
}

/** Replaces node's children with the text, sub- and superscripts as <sub> and <sup> elements (no markup parsing). */
export function setScriptedText(node: HTMLElement, text: string): void {
  const doc = node.ownerDocument;
  node.replaceChildren(
    ...scriptPieces(text).map((piece) => {
      if (piece.position === 'base') return doc.createTextNode(piece.text);
      const element = doc.createElement(piece.position);
      element.textContent = piece.text;
      return element;
    }),
  );
}
