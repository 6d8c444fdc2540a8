import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { propositionA, pitolliMask } from '../../../../src/core/index';
import { useCatalog } from '../../../../src/i18n/catalog';
import it_ from '../../../../src/i18n/it/index';
import { propositionAReason } from '../../../../src/ui/format/propositionA';

// The core's reasons are its own English; the expected Italian is written here from the catalog's words, with
// Italian's decimal comma.
describe('Proposition A’s reasons, with the Italian catalog active', () => {
  const mask = pitolliMask(0.5, 2, 2);
  beforeEach(() => useCatalog('it', it_));
  afterEach(() => useCatalog('en', {}));

  it('say that one function has no pair to compare', () => {
    expect(propositionAReason(propositionA(mask, [new Float64Array([1, 1])], []))).toBe('C’è una sola funzione, quindi nessuna coppia da confrontare.');
  });

  it('say where a basis function is negative, with subscripts', () => {
    const result = propositionA(mask, [new Float64Array([1, -0.5]), new Float64Array([1, 1])], []);
    expect(result.verdict).toBe('fails');
    expect(propositionAReason(result)).toBe(
      'Non vale: b₀ assume il valore −0,5 < 0 dove b₁ > 0, quindi inf b₀/b₁ < 0: la base non è non negativa, dunque non è totalmente positiva.',
    );
  });

  it('say a theorem’s proof, and fall back to the verdict for a reason they do not know', () => {
    const open = { verdict: 'holds' as const, holds: true, worst: null, reason: 'Holds by the theorem: the basis is the clamped B-spline basis of degree 3 (knot insertion), the normalized B-basis of its spline space. In floating point the samples and end limits leave b1/b2 open (infimum ≤ 0.001); the theorem gives 0.' };
    expect(propositionAReason(open)).toBe(
      'Vale per il teorema: la base è la base B-spline vincolata di grado 3 (inserimento di nodi), la B-base normalizzata del suo spazio di spline. In virgola mobile i campioni e i limiti agli estremi lasciano aperta b₁/b₂ (infimo ≤ 0,001); il teorema dà 0.',
    );
    expect(propositionAReason({ ...open, reason: 'Something else.' })).toBe('Proposizione A: vale.');
  });
});
