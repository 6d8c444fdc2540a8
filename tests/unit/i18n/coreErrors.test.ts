import { afterEach, describe, expect, it } from 'vitest';
import { coreErrorText } from '../../../src/i18n/coreErrors';
import { activateLocale } from '../../../src/i18n/locales';
import { makeMask } from '../../../src/schemes/index';
import { schemeError } from '../../../src/state/params';
import type { Scheme } from '../../../src/state/types';

afterEach(() => activateLocale('en'));

/** The core's own English refusal of a scheme, read from makeMask. */
function refusal(scheme: Scheme): string {
  try {
    makeMask(scheme);
  } catch (error) {
    return (error as Error).message;
  }
  throw new Error('the mask was made');
}

const BAD: readonly Scheme[] = [
  { family: 'gpp', m: 3, h: 1.5 } as Scheme,
  { family: 'gpp', m: 5, h: 3, l: 2 } as Scheme,
  { family: 'custom', M: 2, a: [1, 1, 1] } as Scheme,
  { family: 'custom', M: 2, a: [0.5] } as Scheme,
];

describe("the core's refusals on the page", () => {
  it('stay word for word in English', () => {
    for (const scheme of BAD) expect(coreErrorText(refusal(scheme))).toBe(refusal(scheme));
  });

  it('are said in Italian, with decimal commas, each one the core can give for a scheme', async () => {
    await activateLocale('it');
    expect(coreErrorText(refusal(BAD[0]!))).toBe('h deve essere maggiore di m − 1 = 2 per la maschera GPP (m, h) (16), invece è 1,5.');
    expect(coreErrorText(refusal(BAD[2]!))).toBe('i coefficienti: la regola della somma non vale (ogni fase Σ_k a_(Mk+r) deve sommare a 1), invece a_0 + a_2 = 2; a_1 = 1; non c’è una funzione raffinabile normalizzata.');
    for (const scheme of BAD) expect(coreErrorText(refusal(scheme))).not.toBe(refusal(scheme));
    expect(schemeError({ family: 'pitolli', h: 0.5, N: 99, M: 3 } as Scheme)).toBe('N deve essere un numero intero da 2 a 12; 99 è troppo grande');
    expect(schemeError({ family: 'fourpoint', w: 5 } as Scheme)).toBe('w deve essere un numero da −0,0625 a 0,25; 5 è troppo grande');
  });

  it("say the worker's failure in the page's language, and leave an unknown refusal as it is", async () => {
    await activateLocale('fr');
    expect(coreErrorText('The computation failed: boom')).toBe('Le calcul a échoué : boom');
    expect(coreErrorText('something the core never says')).toBe('something the core never says');
  });

  it("name what a budget refuses in the page's words, the core's function by its own name", async () => {
    const values = 'curvePoints at level 9 would produce 5000000 values, more than the cap of 4194304 (2^22); lower the level.';
    const work = 'operatorValues at level 9 on [-3.5, 3.5] would take about 2.1e8 multiply-adds, more than the cap of 134217728 (2^27); lower the level or shorten the mask.';
    await activateLocale('en');
    expect(coreErrorText(values)).toBe(values);
    expect(coreErrorText(work)).toBe(work);
    await activateLocale('it');
    expect(coreErrorText(values)).toBe('curvePoints al livello 9 produrrebbe 5000000 valori, oltre il limite di 4194304 (2^22); abbassa il livello.');
    expect(coreErrorText(work)).toMatch(/^operatorValues al livello 9 su \[−3,5; 3,5\] /);
  });
});
