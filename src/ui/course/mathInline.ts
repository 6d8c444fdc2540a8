import { frac, mi, mn, mo, row, sub, sup, type MathNode } from '../../schemes/mathTree';

/** The TeX commands a lesson's $…$ may use, and what they stand for. */
const SYMBOLS: Readonly<Record<string, string>> = {
  alpha: 'α', beta: 'β', gamma: 'γ', delta: 'δ', epsilon: 'ε', xi: 'ξ', varphi: 'φ', phi: 'φ', psi: 'ψ', lambda: 'λ', mu: 'μ', pi: 'π', sigma: 'σ', kappa: 'κ', rho: 'ρ', tau: 'τ', omega: 'ω',
  Gamma: 'Γ', Delta: 'Δ', Phi: 'Φ', Pi: 'Π', Sigma: 'Σ', Omega: 'Ω',
  sum: '∑', prod: '∏', int: '∫', infty: '∞', partial: '∂', nabla: '∇',
  le: '≤', leq: '≤', ge: '≥', geq: '≥', ne: '≠', neq: '≠', approx: '≈', equiv: '≡', sim: '∼', in: '∈', notin: '∉', subset: '⊂', subseteq: '⊆',
  to: '→', rightarrow: '→', leftarrow: '←', Rightarrow: '⇒', iff: '⇔', mapsto: '↦', cdot: '·', times: '×', pm: '±', mp: '∓', circ: '∘', ldots: '…', cdots: '⋯',
};
const IDENTIFIERS = new Set(['α', 'β', 'γ', 'δ', 'ε', 'ξ', 'φ', 'ψ', 'λ', 'μ', 'π', 'σ', 'κ', 'ρ', 'τ', 'ω', 'Γ', 'Δ', 'Φ', 'Π', 'Σ', 'Ω', '∞', '∂']);
const SPACES = new Set([',', ';', ':', '!', ' ', 'quad', 'qquad']);

/**
 * Inline maths as lessons write it, $a_{k} = h b_{k,N,M}$, as a MathML tree: letters and Greek letters (\varphi)
 * are identifiers, digits numbers, the rest operators; x^2, a_k, x^{N+1}, a_{k,h}, \frac{1}{2} and {…} groups.
 * Anything else is shown as it is typed, never dropped, so that a typo stays visible.
 */
export function parseInlineMath(text: string): MathNode {
  let at = 0;
  const atEnd = (): boolean => at >= text.length;

  function atom(): MathNode | null {
    while (!atEnd() && text[at] === ' ') at++;
    if (atEnd()) return null;
    const char = text[at]!;
    if (char === '{') {
      at++;
      const inner = sequence('}');
      if (text[at] === '}') at++;
      return inner;
    }
    if (char === '\\') {
      const name = /^\\([A-Za-z]+|.)/.exec(text.slice(at))?.[1] ?? '';
      at += 1 + name.length;
      if (name === 'frac') {
        const top = atom() ?? mn('');
        const bottom = atom() ?? mn('');
        return frac(top, bottom);
      }
      if (SPACES.has(name) || name === '') return mo(name === 'quad' || name === 'qquad' ? ' ' : ' ');
      if (name === 'left' || name === 'right') return atom();
      const symbol = SYMBOLS[name] ?? (name.length === 1 ? name : `\\${name}`);
      return IDENTIFIERS.has(symbol) ? mi(symbol) : mo(symbol);
    }
    if (/[0-9.]/.test(char)) {
      const number = /^[0-9]*\.?[0-9]+|^[0-9]+/.exec(text.slice(at))![0];
      at += number.length;
      return mn(number);
    }
    at++;
    if (/\p{L}/u.test(char)) return mi(char);
    return mo(char === '-' ? '−' : char === '*' ? '·' : char);
  }

  function scripted(): MathNode | null {
    let base = atom();
    if (base === null) return null;
    while (!atEnd() && (text[at] === '^' || text[at] === '_')) {
      const kind = text[at++];
      const script = atom() ?? mn('');
      base = kind === '^' ? sup(base, script) : sub(base, script);
    }
    return base;
  }

  function sequence(close: string | null): MathNode {
    const items: MathNode[] = [];
    while (!atEnd() && text[at] !== close) {
      if (text[at] === '}') {
        at++;
        continue;
      }
      const item = scripted();
      if (item !== null) items.push(item);
    }
    return items.length === 1 ? items[0]! : row(...items);
  }

  return sequence(null);
}
