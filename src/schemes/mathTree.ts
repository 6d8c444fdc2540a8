import { formatNumber } from '../text/number';

/** The MathML Core elements the panel writes; a tree of them is plain data, built and tested without a DOM. */
export type MathNode =
  | { readonly tag: 'mi' | 'mn' | 'mo'; readonly text: string }
  | { readonly tag: 'mrow'; readonly children: readonly MathNode[] }
  | { readonly tag: 'msub' | 'msup' | 'mfrac'; readonly children: readonly [MathNode, MathNode] }
  | { readonly tag: 'binomial'; readonly children: readonly [MathNode, MathNode] };

/** An identifier, such as a, z or h (italic). */
export const mi = (text: string): MathNode => ({ tag: 'mi', text });
/** A number written as given. */
export const mn = (text: string): MathNode => ({ tag: 'mn', text });
/** An operator or fence: +, −, ·, =, (, ). */
export const mo = (text: string): MathNode => ({ tag: 'mo', text });
/** A horizontal group. */
export const row = (...children: MathNode[]): MathNode => ({ tag: 'mrow', children });
/** base with a subscript. */
export const sub = (base: MathNode, index: MathNode): MathNode => ({ tag: 'msub', children: [base, index] });
/** base with a superscript. */
export const sup = (base: MathNode, power: MathNode): MathNode => ({ tag: 'msup', children: [base, power] });
/** numerator over denominator. */
export const frac = (numerator: MathNode, denominator: MathNode): MathNode => ({ tag: 'mfrac', children: [numerator, denominator] });
/** The binomial coefficient (n over k), drawn as a fraction without a bar inside parentheses. */
export const binomial = (n: MathNode, k: MathNode): MathNode => ({ tag: 'binomial', children: [n, k] });
/** ( content ). */
export const parens = (...content: MathNode[]): MathNode => row(mo('('), ...content, mo(')'));

/** A real value to four significant digits; a negative one as the operator − before its magnitude. */
export function num(value: number): MathNode {
  const magnitude = mn(formatNumber(Math.abs(value)));
  return value < 0 ? row(mo('−'), magnitude) : magnitude;
}

/** An integer expression such as k − 1 or k + 2: the offset's sign becomes the operator. */
export function offset(name: string, by: number): MathNode {
  if (by === 0) return mi(name);
  return row(mi(name), mo(by < 0 ? '−' : '+'), mn(formatNumber(Math.abs(by))));
}

/** A comma-separated list, for subscripts such as k,N,M. */
export function list(...items: MathNode[]): MathNode {
  return row(...items.flatMap((item, i) => (i === 0 ? [item] : [mo(','), item])));
}

/** The tree read back as linear text (x_k, 2^(−h), (n k)), for accessible names and for tests. */
export function mathText(node: MathNode): string {
  switch (node.tag) {
    case 'mi':
    case 'mn':
    case 'mo':
      return node.text;
    case 'mrow':
      return node.children.map(mathText).join('');
    case 'msub':
      return `${mathText(node.children[0])}_${grouped(node.children[1])}`;
    case 'msup':
      return `${mathText(node.children[0])}^${grouped(node.children[1])}`;
    case 'mfrac':
      return `${grouped(node.children[0])}/${grouped(node.children[1])}`;
    case 'binomial':
      return `C(${mathText(node.children[0])},${mathText(node.children[1])})`;
  }
}

function grouped(node: MathNode): string {
  const text = mathText(node);
  return node.tag === 'mrow' && node.children.length > 1 ? `(${text})` : text;
}

/** The tree's tags without its texts, e.g. mrow(mi,mo,msub(mi,mn)): two trees of one shape differ only in their leaves. */
export function mathShape(node: MathNode): string {
  switch (node.tag) {
    case 'mi':
    case 'mn':
    case 'mo':
      return node.tag;
    default:
      return `${node.tag}(${node.children.map(mathShape).join(',')})`;
  }
}
