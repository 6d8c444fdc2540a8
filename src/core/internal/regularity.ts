import { lowerRadius, upperRadius, type RadiusBound } from './jointSpectralRadius';
import type { CheckedMask, Continuity, Regularity } from './types';

/** φ at x = i/M^level (refinableValues(mask, level).y): given by maskInfo, above the floor. */
export type PhiSampler = (level: number) => Float64Array;
import { clausesText, message, type MessageRef } from './message';

// ρ within this of 1 counts as 1: a spectral radius of exactly 1 (the box, the B-spline's top order) is
// computed to about that, and the order is then not contractive.
const ONE = 1 - 1e-9;
// ρ this far above 1 shows exponential growth of the cascade, beyond rounding.
const GROWTH = 1 + 1e-6;

const digits = (v: number): string => (Number.isFinite(v) ? Number(v.toPrecision(4)).toString() : String(v));
const rounded = (v: number): number => (Number.isFinite(v) ? Number(v.toPrecision(4)) : v);
const order = (k: number): MessageRef => (k === 0 ? message('reason.reg.order0') : message('reason.reg.orderK', { k }));

/** What was learnt about the difference scheme of order k, d_k(z) = M^k a(z)/σ(z)^(k+1), σ = 1 + z + … + z^(M−1). */
interface OrderTest {
  readonly k: number;
  readonly lower: RadiusBound;
  readonly upper: RadiusBound & { readonly below: RadiusBound | null };
}

/** What maskInfo has already read from the symbol a(z) = σ(z)^c q(z): c = `factors`, q = `remainder`. */
export interface SymbolFacts {
  readonly remainder: Float64Array;
  readonly factors: number;
  readonly sumRule: boolean;
  readonly phaseSums: readonly number[];
}

/**
 * Convergence and smoothness of the scheme from its difference schemes (Dyn's theorem, for any M):
 * S_a is C^k when d_k = M^k a/σ^(k+1) is contractive, ‖S_(d_k)^L‖∞ < 1 for some L, and it is not C^k when
 * ρ∞(S_(d_k)) ≥ 1, shown by one product of d_k's window matrices with spectral radius ≥ 1; nor is it C^c when
 * σ^(c+1) does not divide a. Hölder exponent α of the limit: k − log_M ρ∞(S_(d_k)).
 * `remainder` is q = a/σ^c for the c = `factors` found.
 */
export function regularity(mask: CheckedMask, { remainder, factors, sumRule, phaseSums }: SymbolFacts, phiAt: PhiSampler): Regularity {
  const M = mask.dilation;
  if (!sumRule || factors < 1) {
    const sums = phaseSums.map(digits).join(', ');
    const testMessage = [message('reason.reg.sumRule', { sums })];
    return { converges: false, continuity: 'unknown', smoothness: -1, smoothnessExact: false, holder: null, test: clausesText(testMessage), testMessage };
  }
  const tests = new Map<number, OrderTest>();
  let proven = -1;
  for (let k = factors - 1; k >= 0; k--) {
    const d = differenceMask(remainder, M, factors, k);
    const lower = lowerRadius(d, M);
    const upper = lower.value >= ONE ? { value: Infinity, length: 0, below: null } : upperRadius(d, M);
    tests.set(k, { k, lower, upper });
    if (upper.below) {
      proven = k;
      break;
    }
  }
  const next = tests.get(proven + 1);
  const smoothnessExact = proven + 1 === factors || (next !== undefined && next.lower.value >= ONE);
  const first = tests.get(0);
  const converges = proven >= 0 ? true : first && first.lower.value >= ONE ? false : null;
  const continuity: Continuity =
    proven >= 0 ? 'continuous' : !first || converges === null ? 'unknown' : first.lower.value > GROWTH ? 'unbounded' : jumps(mask, phiAt) ? 'discontinuous' : 'unknown';
  const testMessage = describe(tests, factors, { smoothness: proven, smoothnessExact, continuity });
  return {
    converges,
    continuity,
    smoothness: proven,
    smoothnessExact,
    holder: proven >= 0 ? holder(tests.get(proven)!, next, M, factors) : null,
    test: clausesText(testMessage),
    testMessage,
  };
}

/**
 * Whether exact φ has jumps that refinement does not shrink: the largest step between neighbouring samples
 * φ(i/M^J) stays above half its size as J grows by about 4 binary digits (a continuous φ's steps shrink).
 */
function jumps(mask: CheckedMask, phiAt: PhiSampler): boolean {
  const M = mask.dilation;
  const L = Math.max(1, Math.ceil((mask.coefficients.length - 1) / (M - 1)));
  const coarse = Math.max(1, Math.floor(Math.log(2 ** 9 / L) / Math.log(M)));
  const fine = coarse + Math.ceil(4 / Math.log2(M));
  try {
    return largestStep(phiAt(fine)) > 0.5 * largestStep(phiAt(coarse));
  } catch {
    return false;
  }
}

function largestStep(y: Float64Array): number {
  let largest = Math.max(Math.abs(y[0]!), Math.abs(y[y.length - 1]!));
  for (let i = 1; i < y.length; i++) largest = Math.max(largest, Math.abs(y[i]! - y[i - 1]!));
  return largest;
}

/** d_k = M^k σ^(c−k−1) q: the mask of the k-th divided-difference scheme, for a = σ^c q. */
export function differenceMask(remainder: Float64Array, M: number, factors: number, k: number): Float64Array {
  let d = Float64Array.from(remainder, (v) => v * M ** k);
  for (let j = 0; j < factors - k - 1; j++) {
    const next = new Float64Array(d.length + M - 1);
    d.forEach((v, i) => {
      for (let s = 0; s < M; s++) next[i + s]! += v;
    });
    d = next;
  }
  return d;
}

function holder(test: OrderTest, next: OrderTest | undefined, M: number, factors: number): { lower: number; upper: number } {
  const log = (v: number) => Math.log(v) / Math.log(M);
  const lower = test.k - log(test.upper.value);
  const upperFromK = test.lower.value > 0 ? test.k - log(test.lower.value) : Infinity;
  const upperFromNext = next && next.lower.value > 0 ? next.k - log(next.lower.value) : Infinity;
  return { lower, upper: Math.max(lower, Math.min(factors, upperFromK, upperFromNext)) };
}

function describe(tests: Map<number, OrderTest>, factors: number, found: Pick<Regularity, 'smoothness' | 'smoothnessExact' | 'continuity'>): MessageRef[] {
  const { smoothness: proven, smoothnessExact: exact, continuity } = found;
  const parts: MessageRef[] = [];
  const C = (k: number): string => `C${sup(k)}`;
  if (proven >= 0) {
    const { below } = tests.get(proven)!.upper;
    parts.push(message('reason.reg.contractive', { C: C(proven), order: order(proven), length: below!.length, norm: rounded(below!.value) }));
  }
  const next = tests.get(proven + 1);
  if (next && next.lower.value >= ONE) {
    const { value, length } = next.lower;
    const witness = length === 1 ? message('reason.reg.witness1', { rho: rounded(value) }) : message('reason.reg.witnessN', { length, rho: rounded(value) });
    parts.push(proven >= 0
      ? message('reason.reg.notCk', { C: C(proven + 1), order: order(proven + 1), witness })
      : message('reason.reg.noConvergence', { order: order(proven + 1), witness }));
  } else if (proven + 1 === factors) {
    parts.push(message('reason.reg.onlyFactors', { C: C(factors), count: factors }));
  } else if (!exact) {
    parts.push(message('reason.reg.undecided', { C: C(proven + 1), order: order(proven + 1), lower: rounded(next?.lower.value ?? 0), upper: rounded(next?.upper.value ?? Infinity) }));
  }
  if (continuity === 'unbounded') parts.push(message('reason.reg.unbounded', { rho: rounded(tests.get(0)!.lower.value) }));
  if (continuity === 'discontinuous') parts.push(message('reason.reg.discontinuous'));
  if (continuity === 'unknown' && proven < 0 && next && next.lower.value >= ONE) parts.push(message('reason.reg.mayBeContinuous'));
  return parts;
}

const SUPERSCRIPTS = '⁰¹²³⁴⁵⁶⁷⁸⁹';
function sup(k: number): string {
  return k < 0 ? '⁻¹' : [...String(k)].map((c) => SUPERSCRIPTS[Number(c)]).join('');
}
