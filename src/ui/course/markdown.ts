import { mathElement } from '../properties/mathml';
import { parseInlineMath } from './mathInline';

/*
 * A lesson's text: a small Markdown subset, built with DOM calls only (no markup is ever parsed from the text).
 * Blocks: paragraphs separated by a blank line, "- " list items, a line of its own that is $…$ displayed maths.
 * Inline: **bold**, *italic*, `code`, $maths$ (MathML, mathInline.ts). Everything else is plain text.
 */

const INLINE = /(\*\*[^*]+\*\*|\*[^*\s][^*]*\*|`[^`]+`|\$[^$]+\$)/;

function inline(doc: Document, text: string, parent: HTMLElement): void {
  for (const part of text.split(INLINE)) {
    if (part === '') continue;
    if (part.startsWith('**') && part.endsWith('**') && part.length > 4) {
      const strong = doc.createElement('strong');
      inline(doc, part.slice(2, -2), strong);
      parent.append(strong);
    } else if (part.startsWith('`') && part.endsWith('`') && part.length > 2) {
      const code = doc.createElement('code');
      code.textContent = part.slice(1, -1);
      parent.append(code);
    } else if (part.startsWith('$') && part.endsWith('$') && part.length > 2) {
      parent.append(mathOf(doc, part.slice(1, -1), 'inline'));
    } else if (part.startsWith('*') && part.endsWith('*') && part.length > 2) {
      const em = doc.createElement('em');
      inline(doc, part.slice(1, -1), em);
      parent.append(em);
    } else {
      parent.append(doc.createTextNode(part));
    }
  }
}

function mathOf(doc: Document, tex: string, display: 'inline' | 'block'): Element {
  const math = mathElement(doc, parseInlineMath(tex));
  math.setAttribute('display', display);
  // What a screen reader and a copy hold: the maths as it was typed.
  math.setAttribute('alttext', tex);
  return math;
}

/** The nodes of a lesson text, block by block. */
export function renderMarkdown(doc: Document, text: string): Node[] {
  const blocks: Node[] = [];
  for (const block of text.replace(/\r\n?/g, '\n').split(/\n\s*\n/)) {
    const lines = block.split('\n').map((line) => line.trim()).filter((line) => line !== '');
    if (lines.length === 0) continue;
    if (lines.every((line) => /^[-*] /.test(line))) {
      const list = doc.createElement('ul');
      for (const line of lines) {
        const item = doc.createElement('li');
        inline(doc, line.slice(2), item);
        list.append(item);
      }
      blocks.push(list);
      continue;
    }
    const whole = lines.join(' ');
    if (/^\$[^$]+\$$/.test(whole)) {
      const wrap = doc.createElement('div');
      wrap.className = 'course-display';
      wrap.append(mathOf(doc, whole.slice(1, -1), 'block'));
      blocks.push(wrap);
      continue;
    }
    const paragraph = doc.createElement('p');
    inline(doc, whole, paragraph);
    blocks.push(paragraph);
  }
  return blocks;
}
