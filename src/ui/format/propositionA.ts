import type { PropositionA } from '../../worker/jobs/bbasis';
import { t, type MessageKey, type Vars } from '../../i18n/catalog';
import { subscript } from '../../text/number';
import { localNumber } from './localNumber';

// The core gives Proposition A's reason in English (its package API); the page says it in its own language, knowing
// each reason by its kind. The numbers are read back from the English, where the core wrote them to 3 digits.

const b = (index: string): string => `b${subscript(Number(index))}`;
const value = (text: string): string => localNumber(Number(text));

interface Kind {
  readonly pattern: RegExp;
  readonly key: MessageKey;
  readonly vars?: (match: RegExpMatchArray, theorem: string) => Vars;
}

const KINDS: readonly Kind[] = [
  { pattern: /^There is one function/, key: 'errors.propA.one' },
  { pattern: /^Fails: b(\d+) takes the value (\S+) < 0 where b(\d+) > 0/, key: 'errors.propA.negative', vars: (m) => ({ bi: b(m[1]!), value: value(m[2]!), bj: b(m[3]!) }) },
  { pattern: /^Fails: inf b(\d+)\/b(\d+) = (\S+) > 0/, key: 'errors.propA.broken', vars: (m) => ({ bi: b(m[1]!), bj: b(m[2]!), value: value(m[3]!) }) },
  { pattern: /^Every pair is settled/, key: 'errors.propA.settled' },
  {
    pattern: /^Holds by the theorem: .* In floating point the samples and end limits leave b(\d+)\/b(\d+) open \(infimum ≤ (\S+)\)/,
    key: 'errors.propA.open',
    vars: (m, theorem) => ({ theorem, pair: `${b(m[1]!)}/${b(m[2]!)}`, value: value(m[3]!) }),
  },
  { pattern: /^Undecided: the end limits of b(\d+)\/b(\d+) drown in rounding \(the entries of C reach (\S+)\)/, key: 'errors.propA.rounding', vars: (m) => ({ bi: b(m[1]!), bj: b(m[2]!), value: value(m[3]!) }) },
  { pattern: /^Undecided: the end matrix A0/, key: 'errors.propA.noSchur' },
];

/** The theorem a "holds by the theorem" reason names, in the page's language; `tpReason` is why φ is totally positive. */
function theoremText(reason: string, tpReason: string | undefined): string {
  const degree = /clamped B-spline basis of degree (\d+)/.exec(reason);
  if (degree) return t('errors.propA.bspline', { degree: degree[1]! });
  const why = tpReason === undefined || tpReason === '' ? t('errors.propA.tpProven') : tpReason.replace(/\.$/, '');
  return t('errors.propA.tp', { reason: why });
}

/** Proposition A's reason in the page's language; `tpReason` is the mask's total-positivity reason, said there too. */
export function propositionAReason(result: PropositionA, tpReason?: string): string {
  const theorem = theoremText(result.reason, tpReason);
  for (const kind of KINDS) {
    const match = kind.pattern.exec(result.reason);
    if (match) return t(kind.key, kind.vars?.(match, theorem) ?? {});
  }
  return t('errors.propA.other', { verdict: t(`teach.bbasis.verdict.${result.verdict}`) });
}
