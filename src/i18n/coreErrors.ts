import { decimalMark, t, type MessageKey } from './catalog';
import { expressionErrorText } from './expressionErrors';

// The core refuses in English (its package API, one RangeError per fault); the page says the refusals a user can
// meet (a link's GPP h, a custom mask, a budget) in its own language, knowing each by its words. Any other stays as
// the core wrote it.

/** The core's digits ('.', '-') as the active locale writes them; English keeps the core's own text. */
function digits(text: string): string {
  const mark = decimalMark();
  if (mark === '.') return text;
  const signed = text.replace(/(^|[^\w])-(?=\d)/g, '$1−');
  // With a decimal comma, the numbers of a list are parted by semicolons: "a_0 + a_2 = 0,5; a_1 = 0,5".
  return signed.replace(/(\d)\.(?=\d)/g, `$1${mark}`).replace(/, (?=a_)/g, '; ');
}

interface Kind {
  readonly pattern: RegExp;
  readonly key: MessageKey;
  /**
   * The message's names for the pattern's groups, in order: '#' ends a number, '*' a nested refusal, '@' a core name,
   * '~' what a budget refuses ("curvePoints at level 9").
   */
  readonly names: readonly string[];
}

const KINDS: readonly Kind[] = [
  { pattern: /^h must be greater than m − 1 = (\S+) for the GPP \(m, h\) mask \(16\), got (\S+?)\.?$/, key: 'refuse.core.gpp2', names: ['bound#', 'h#'] },
  { pattern: /^h must be greater than m − 2 \+ log2\(1 \+ 2\^\(l−1\)\) = (\S+) for the GPP \(m, h, l\) mask \(20\), got (\S+?)\.?$/, key: 'refuse.core.gpp4', names: ['bound#', 'h#'] },
  { pattern: /^M must be 2 or 3 for the Pitolli family \(25\), got ([^:.]+)(?::.*)?\.?$/, key: 'refuse.core.pitolliM', names: ['M#'] },
  { pattern: /^(\S+) must satisfy the sum rule \(each phase Σ_k a_\(Mk\+r\) sums to 1\), got (.+): it has no normalised refinable function\.?$/, key: 'refuse.core.sumRule', names: ['name@', 'sums#'] },
  { pattern: /^(\S+) must hold at least 2 numbers, got (\d+)\.?$/, key: 'refuse.core.atLeast', names: ['name@', 'count'] },
  { pattern: /^(\S+) must hold at most (\d+) numbers, got (\d+)\.?$/, key: 'refuse.core.atMost', names: ['name@', 'max', 'count'] },
  { pattern: /^(\S+) must hold at most (\d+) numbers for M = (\d+) \(φ's support at most (\d+) long\), got (\d+)\.?$/, key: 'refuse.core.atMostFor', names: ['name@', 'max', 'M', 'support', 'count'] },
  { pattern: /^(\S+) must be finite numbers; (a_\d+) is (\S+?)\.?$/, key: 'refuse.core.finite', names: ['name@', 'coefficient', 'value'] },
  { pattern: /^(.+) would produce (\d+) values, more than the cap of (\d+) \(2\^22\); lower the level\.$/, key: 'refuse.core.values', names: ['what~', 'count', 'max'] },
  { pattern: /^(.+) would take about (\S+) multiply-adds, more than the cap of (\d+) \(2\^27\); lower the level or shorten the mask\.$/, key: 'refuse.core.work', names: ['what~', 'count#', 'max'] },
  { pattern: /^The computation failed: ([\s\S]*)$/, key: 'refuse.worker.failed', names: ['detail*'] },
  { pattern: /^The result could not be sent: ([\s\S]*)$/, key: 'refuse.worker.notSent', names: ['detail*'] },
];

// The core's own names of what it refuses, as the page says them.
const CORE_NAMES: Readonly<Record<string, MessageKey>> = { coefficients: 'refuse.core.coefficients', mask: 'refuse.core.mask' };
const coreName = (name: string): string => (Object.hasOwn(CORE_NAMES, name) ? t(CORE_NAMES[name]!) : name);

/**
 * What a budget refuses: the core's function, by its name (code, the same in every language), and where it works
 * ("curvePoints at level 9", "operatorValues at level 9 on [−3, 3]", "subdivideLevels to level 4").
 */
function budgetWhat(english: string): string {
  const on = /^(.+) on \[(\S+), (\S+)\]$/.exec(english);
  if (on !== null) return t('refuse.core.on', { what: budgetWhat(on[1]!), a: digits(on[2]!), b: digits(on[3]!) });
  const at = /^(\w+) (at|to) level (\d+)$/.exec(english);
  if (at === null) return english;
  return t(at[2] === 'at' ? 'refuse.core.atLevel' : 'refuse.core.toLevel', { name: at[1]!, level: at[3]! });
}

/** A refusal of the core (or of the worker around it) in the active locale; one it does not know, as it is. */
export function coreErrorText(english: string): string {
  for (const kind of KINDS) {
    const match = kind.pattern.exec(english);
    if (match === null) continue;
    const vars: Record<string, string> = {};
    kind.names.forEach((name, index) => {
      const value = match[index + 1] ?? '';
      if (name.endsWith('#')) vars[name.slice(0, -1)] = digits(value);
      else if (name.endsWith('*')) vars[name.slice(0, -1)] = coreErrorText(value);
      else if (name.endsWith('@')) vars[name.slice(0, -1)] = coreName(value);
      else if (name.endsWith('~')) vars[name.slice(0, -1)] = budgetWhat(value);
      else vars[name] = value;
    });
    const text = t(kind.key, vars);
    // The core's full stop is kept: the caller decides whether the refusal is a sentence or a clause.
    return english.endsWith('.') && !text.endsWith('.') ? `${text}.` : text;
  }
  return expressionErrorText(english) ?? english;
}
