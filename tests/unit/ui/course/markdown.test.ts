import { describe, expect, test } from 'vitest';
import { renderMarkdown } from '../../../../src/ui/course/markdown';

const MATHML = 'http://www.w3.org/1998/Math/MathML';

function rendered(text: string): HTMLElement {
  const wrap = document.createElement('div');
  wrap.append(...renderMarkdown(document, text));
  return wrap;
}

/** An element tree as nested tags and text, namespaces checked on the way: independent of how it was built. */
function shape(node: Node): string {
  if (node.nodeType === Node.TEXT_NODE) return node.textContent ?? '';
  const element = node as Element;
  const name = element.localName;
  const isMath = ['math', 'mi', 'mn', 'mo', 'mrow', 'msub', 'msup', 'mfrac'].includes(name);
  if (isMath) expect(element.namespaceURI).toBe(MATHML);
  return `<${name}>${Array.from(element.childNodes, shape).join('')}</${name}>`;
}

describe('a lesson text', () => {
  test('inline maths is MathML: a_{k} is a subscript, x^2 a superscript, \\frac a fraction, \\varphi and \\ge symbols', () => {
    const wrap = rendered('Here $a_{k} = x^2$, $\\frac{1}{2}$ and $\\varphi \\ge 0$.');
    expect(shape(wrap.firstChild!)).toBe(
      '<p>Here <math><mrow><msub><mi>a</mi><mi>k</mi></msub><mo>=</mo><msup><mi>x</mi><mn>2</mn></msup></mrow></math>, '
      + '<math><mfrac><mn>1</mn><mn>2</mn></mfrac></math> and <math><mrow><mi>φ</mi><mo>≥</mo><mn>0</mn></mrow></math>.</p>',
    );
    const maths = wrap.querySelectorAll('math');
    expect(Array.from(maths, (m) => m.getAttribute('display'))).toEqual(['inline', 'inline', 'inline']);
    expect(maths[0]!.getAttribute('alttext')).toBe('a_{k} = x^2');
  });

  test('a paragraph that is only $…$ is displayed maths; a minus is U+2212', () => {
    const wrap = rendered('$(1 - h) b_{k-1}$');
    const math = wrap.querySelector('div.course-display > math')!;
    expect(math.getAttribute('display')).toBe('block');
    expect(shape(math)).toBe('<math><mrow><mo>(</mo><mn>1</mn><mo>−</mo><mi>h</mi><mo>)</mo><msub><mi>b</mi><mrow><mi>k</mi><mo>−</mo><mn>1</mn></mrow></msub></mrow></math>');
  });

  test('blank lines part paragraphs; "- " lines make a list; **bold**, *italic* and `code`', () => {
    const wrap = rendered('One **big** and *small* `h`\nstill one.\n\n- first\n- second $M$\n\nTwo.');
    expect(Array.from(wrap.children, (c) => c.localName)).toEqual(['p', 'ul', 'p']);
    expect(shape(wrap.children[0]!)).toBe('<p>One <strong>big</strong> and <em>small</em> <code>h</code> still one.</p>');
    expect(shape(wrap.children[1]!)).toBe('<ul><li>first</li><li>second <math><mi>M</mi></math></li></ul>');
  });

  test('markup in the text stays text: nothing is parsed as HTML', () => {
    const wrap = rendered('<img src=x onerror=alert(1)> and <b>$x$</b>');
    expect(wrap.querySelector('img, b')).toBeNull();
    expect(wrap.textContent).toContain('<img src=x onerror=alert(1)>');
  });

  test('an unknown command is shown as typed, never dropped', () => {
    expect(rendered('$\\foo x$').querySelector('math')!.textContent).toBe('\\foox');
  });
});
