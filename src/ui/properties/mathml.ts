import { setText } from '../draw/domWrites';
import { mathShape, mathText, type MathNode } from '../../schemes/mathTree';
import { localDigits } from '../format/localNumber';

export const MATHML_NS = 'http://www.w3.org/1998/Math/MathML';

/** A display-mode <math> element holding the tree, built with DOM calls only (MathML Core, no markup parsing). */
export function mathElement(doc: Document, node: MathNode): MathMLElement {
  const math = doc.createElementNS(MATHML_NS, 'math');
  math.setAttribute('display', 'block');
  math.append(build(doc, node));
  return math;
}

// A number of the formula (0.5 · b) with the locale's decimal mark; names and operators as they are.
const leafText = (node: Extract<MathNode, { tag: 'mi' | 'mn' | 'mo' }>): string => (node.tag === 'mn' ? localDigits(node.text) : node.text);

function build(doc: Document, node: MathNode): MathMLElement {
  switch (node.tag) {
    case 'mi':
    case 'mn':
    case 'mo': {
      const leaf = doc.createElementNS(MATHML_NS, node.tag);
      leaf.textContent = leafText(node);
      return leaf;
    }
    case 'mrow':
    case 'msub':
    case 'msup':
    case 'mfrac': {
      const element = doc.createElementNS(MATHML_NS, node.tag);
      for (const child of node.children) element.append(build(doc, child));
      return element;
    }
    case 'binomial': {
      const stack = doc.createElementNS(MATHML_NS, 'mfrac');
      stack.setAttribute('linethickness', '0');
      for (const child of node.children) stack.append(build(doc, child));
      const group = doc.createElementNS(MATHML_NS, 'mrow');
      group.append(fence(doc, '('), stack, fence(doc, ')'));
      return group;
    }
  }
}

function fence(doc: Document, text: string): MathMLElement {
  const mo = doc.createElementNS(MATHML_NS, 'mo');
  mo.textContent = text;
  return mo;
}

/** Rewrites the leaves' texts of an element that build() made from a tree of the same shape as `node`. */
function patchLeaves(element: Element, node: MathNode): void {
  switch (node.tag) {
    case 'mi':
    case 'mn':
    case 'mo':
      setText(element, leafText(node));
      return;
    case 'binomial': {
      // build() wraps the stack in fences: mrow(mo, mfrac, mo).
      const stack = element.children[1]!;
      node.children.forEach((child, i) => patchLeaves(stack.children[i]!, child));
      return;
    }
    default:
      node.children.forEach((child, i) => patchLeaves(element.children[i]!, child));
  }
}

export interface MathLines {
  /**
   * Shows one block <math> per line; nothing is written when the formula's text is unchanged, and when only
   * numbers change (a sweep of h) the leaves are rewritten in place rather than the elements rebuilt.
   */
  show(lines: readonly MathNode[]): void;
}

/** A container of display formulas that a view can refresh on every render without DOM churn. */
export function createMathLines(container: HTMLElement): MathLines {
  let shownText = '';
  let shownShape = '';
  return {
    show(lines) {
      const text = lines.map(mathText).join('\n');
      if (text === shownText) return;
      shownText = text;
      const shape = lines.map(mathShape).join('\n');
      if (shape === shownShape) {
        lines.forEach((line, i) => patchLeaves(container.children[i]!.firstElementChild!, line));
        return;
      }
      shownShape = shape;
      container.replaceChildren(...lines.map((line) => mathElement(container.ownerDocument, line)));
    },
  };
}
