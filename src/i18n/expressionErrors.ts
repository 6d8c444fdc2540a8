import { t, type MessageKey, type Vars } from './catalog';

// The core's expression parser refuses in English (its package API); f(x), a typed mask entry and fn= in a link
// show its refusal, so the page says it in its own language, knowing each by its words.

interface Kind {
  readonly pattern: RegExp;
  readonly key: MessageKey;
  readonly vars: (match: RegExpExecArray) => Vars;
}

const KINDS: readonly Kind[] = [
  { pattern: /^enter an expression in x, for example abs\(x\)$/, key: 'refuse.expr.empty', vars: () => ({}) },
  { pattern: /^missing '\)' for the '\(' at column (\d+)$/, key: 'refuse.expr.missingClose', vars: (m) => ({ column: m[1]! }) },
  { pattern: /^the expression nests deeper than (\d+) levels$/, key: 'refuse.expr.nesting', vars: (m) => ({ max: m[1]! }) },
  { pattern: /^comparisons cannot be chained; use if\(\) or parentheses before '(.*)'$/s, key: 'refuse.expr.chained', vars: (m) => ({ token: m[1]! }) },
  { pattern: /^the expression ends too early: expected a number, x or a function$/, key: 'refuse.expr.endsEarly', vars: () => ({}) },
  { pattern: /^unexpected character '(.*)'$/s, key: 'refuse.expr.character', vars: (m) => ({ token: m[1]! }) },
  { pattern: /^unexpected '(.*)'$/s, key: 'refuse.expr.unexpected', vars: (m) => ({ token: m[1]! }) },
  { pattern: /^unknown function '(.*)'$/s, key: 'refuse.expr.unknownFunction', vars: (m) => ({ name: m[1]! }) },
  { pattern: /^unknown name '(.*)'$/s, key: 'refuse.expr.unknownName', vars: (m) => ({ name: m[1]! }) },
  { pattern: /^expected '\(' after the function '(.*)'$/s, key: 'refuse.expr.openAfter', vars: (m) => ({ name: m[1]! }) },
  { pattern: /^'(.*)' takes (\d+) arguments?, got (\d+)$/s, key: 'refuse.expr.arguments', vars: (m) => ({ name: m[1]!, count: Number(m[2]), got: m[3]! }) },
  { pattern: /^'(.*)' takes (\d+) to (\d+) arguments, got (\d+)$/s, key: 'refuse.expr.argumentsRange', vars: (m) => ({ name: m[1]!, min: m[2]!, max: m[3]!, got: m[4]! }) },
  { pattern: /^expected '\)' but found '(.*)'$/s, key: 'refuse.expr.expectedClose', vars: (m) => ({ token: m[1]! }) },
  { pattern: /^the expression is longer than (\d+) characters \((\d+)\)$/, key: 'refuse.expr.tooLong', vars: (m) => ({ max: m[1]!, length: m[2]! }) },
  { pattern: /^expected a digit before or after '\.'$/, key: 'refuse.expr.digitAround', vars: () => ({}) },
  { pattern: /^expected a number after '(.*)'$/s, key: 'refuse.expr.numberAfter', vars: (m) => ({ token: m[1]! }) },
];

function problemText(english: string): string | null {
  for (const kind of KINDS) {
    const match = kind.pattern.exec(english);
    if (match !== null) return t(kind.key, kind.vars(match));
  }
  return null;
}

/** The parser's refusal of an expression in the active locale, or null when it is not one of the parser's. */
export function expressionErrorText(english: string): string | null {
  const whole = problemText(english);
  if (whole !== null) return whole;
  const at = /^([\s\S]*) at column (\d+)$/.exec(english);
  const problem = at === null ? null : problemText(at[1]!);
  return problem === null ? null : t('refuse.expr.column', { problem, column: at![2]! });
}
