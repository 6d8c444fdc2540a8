/**
 * A sentence of the core named by a key and its values, not written out: the app says it in the reader's language
 * (src/i18n: the catalog holds the words under the same key); the package, which has no catalog, in English
 * (englishText, from CORE_ENGLISH).
 */
export interface MessageRef {
  readonly key: CoreMessageKey;
  readonly params?: Readonly<Record<string, MessageParam>>;
}

/** A value put into a message: text, a number (written as the reader's locale writes it), a message, or clauses. */
export type MessageParam = string | number | MessageRef | readonly MessageRef[];

type Plural = { readonly one: string; readonly other: string };

/** The English of every core message; src/i18n/en/reasons.ts holds the same words (a unit test compares them). */
export const CORE_ENGLISH = {
  'reason.tp.boxPower': 'the symbol is a power of 1 + z + … + z^(M−1): φ is a (shifted) cardinal B-spline, which is totally positive.',
  'reason.tp.hurwitz': 'M = 2, the mask is symmetric and positive and its symbol is Hurwitz (second paper, §1).',
  'reason.tp.none': 'no theorem covers this mask: the papers prove it only for M = 2 with a Hurwitz symbol and a symmetric, positive mask.',
  'reason.tp.tooLong': 'its symbol is too long to test.',
  'reason.tp.pitolliFirst': '0 ≤ h = {h} ≤ 1: the first paper proves φ totally positive (its refs. [10], [12]).',
  'reason.tp.pitolliGpp': 'h = {h} is in 0 < h < 2: this mask is GPP (m, h′) with m = N and h′ = N − log2 {h}, whose symbol is Hurwitz (second paper).',
  'reason.tp.pitolliOutside2': 'h = {h} is outside [0, 2), the range the papers prove for M = 2 ([0, 1] in the first, 0 < h < 2 through GPP (m, h)).',
  'reason.tp.pitolliOutside': 'h = {h} is outside [0, 1], the range the first paper proves for M = {M}.',
  'reason.tp.gpp2': 'h = {h} > m − 1 = {bound}: the symbol (17) is Hurwitz (second paper).',
  'reason.tp.gpp2Outside': 'h = {h} is outside h > m − 1 = {bound}, the range where the second paper proves the symbol (17) Hurwitz.',
  'reason.tp.gpp4': 'm > 3 and h > m − 2 + log2(1 + 2^(l−1)) = {bound}: the symbol (19) is Hurwitz (second paper).',
  'reason.tp.gpp4Outside': 'm = {m}, h = {h} is outside m > 3 and h > m − 2 + log2(1 + 2^(l−1)) = {bound}, the range the second paper proves.',
  'reason.tp.bspline': 'cardinal B-splines are totally positive.',
  'reason.tp.fourpoint': "no theorem covers the four-point mask: the papers' theorems need a positive mask, and this one has a_1 = a_5 = 0.",
  'reason.tp.fourpointNegative': "no theorem covers the four-point mask: the papers' theorems need a positive mask, and this one has a_1 = a_5 = 0 and a_0 = a_6 = −w = {w} < 0.",
  'reason.reg.sumRule': 'the sum rule fails (phase sums {sums}; each must be 1): the subdivision scheme does not converge',
  'reason.reg.order0': 'the difference scheme',
  'reason.reg.orderK': 'the divided-difference scheme of order {k}',
  'reason.reg.contractive': 'φ is {C}: {order} is contractive, ‖S^{length}‖∞ = {norm} < 1',
  'reason.reg.witness1': 'a window matrix with spectral radius {rho}',
  'reason.reg.witnessN': 'a product of {length} window matrices with spectral radius {rho}^{length}',
  'reason.reg.notCk': 'not {C}: {order} has {witness} ≥ 1',
  'reason.reg.noConvergence': 'the subdivision scheme does not converge: {order} has {witness} ≥ 1',
  'reason.reg.onlyFactors': { one: 'not {C}: the symbol has only {count} factor (1 + z + … + z^(M−1))', other: 'not {C}: the symbol has only {count} factors (1 + z + … + z^(M−1))' },
  'reason.reg.undecided': '{C} is undecided: {order} has {lower} ≤ ρ ≤ {upper}',
  'reason.reg.unbounded': 'φ is not bounded: the cascade grows at least like {rho}^J',
  'reason.reg.discontinuous': 'φ is not continuous: its jumps do not shrink under refinement',
  'reason.reg.mayBeContinuous': 'yet the jumps of φ shrink under refinement: φ may be continuous with linearly dependent shifts',
  'reason.noLimit': 'No limit curve is drawn for this mask: {test} The φ chart shows its cascade, which does not converge.',
} as const satisfies Readonly<Record<string, string | Plural>>;

export type CoreMessageKey = keyof typeof CORE_ENGLISH;

export const message = (key: CoreMessageKey, params?: MessageRef['params']): MessageRef => (params === undefined ? { key } : { key, params });

/** A number as the papers print it: the shortest exact digits, with a true minus sign. */
const numberText = (value: number): string => (value < 0 ? `−${String(-value)}` : String(value));

/** The message in English: numbers in their shortest exact digits, clauses joined by semicolons and closed by a full stop. */
export function englishText(ref: MessageRef): string {
  const template: string | Plural = CORE_ENGLISH[ref.key];
  const count = ref.params?.count;
  const chosen = typeof template === 'string' ? template : count === 1 ? template.one : template.other;
  return chosen.replace(/\{(\w+)\}/g, (whole, name: string) => {
    const value = ref.params?.[name];
    return value === undefined ? whole : paramText(value);
  });
}

function paramText(value: MessageParam): string {
  if (typeof value === 'string') return value;
  if (typeof value === 'number') return numberText(value);
  if (isClauses(value)) return clausesText(value);
  return englishText(value);
}

const isClauses = (value: MessageRef | readonly MessageRef[]): value is readonly MessageRef[] => Array.isArray(value);

/** Clauses as one English sentence: "a; b." */
export const clausesText = (clauses: readonly MessageRef[]): string => `${clauses.map(englishText).join('; ')}.`;

/** A total-positivity verdict with its reason both as a message and in English (for the package). */
export const verdictOf = (proven: boolean, ref: MessageRef): { readonly proven: boolean; readonly reason: string; readonly message: MessageRef } => ({
  proven,
  reason: englishText(ref),
  message: ref,
});
