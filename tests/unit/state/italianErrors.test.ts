import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { useCatalog } from '../../../src/i18n/catalog';
import it_ from '../../../src/i18n/it/index';
import { parsePointsCsv, formatPointsCsv } from '../../../src/state/points/csv';
import { exportJson, importJson } from '../../../src/state/json';
import { DESIGNS_KEY, listSaved, openDesign, saveDesign } from '../../../src/state/savedDesigns';
import { deleteDamaged, listDamaged } from '../../../src/state/recovery';
import { familyOf } from '../../../src/schemes/index';
import { FAMILY_KEYS } from '../../../src/state/link/schemeKeys';
import { paramSpecs } from '../../../src/state/params';
import { parseTransform } from '../../../src/state/points/svgTransform';
import type { Scheme } from '../../../src/state/types';
import { unpackLesson } from '../../../src/state/course/codec';
import { defaultDesign, initialState } from '../../../src/state/defaults';
import { reduce } from '../../../src/state/reducer';
import { memoryStorage } from './arbitraries';
import { customMaskError } from '../../../src/state/custom/coefficients';

// The expected Italian is written here from the catalog's words, not produced by the code under test.
describe('the state layer’s errors and notes, with the Italian catalog active', () => {
  beforeEach(() => useCatalog('it', it_));
  afterEach(() => useCatalog('en', {}));

  it('refuses a bad CSV in Italian, naming the line', () => {
    const hint = 'scrivi un punto per riga come x,y o x<Tab>y';
    expect(parsePointsCsv('1,2\nfoo')).toEqual({ ok: false, error: `Riga 2: 'foo' ha un solo valore; ${hint}. Non è stato cambiato nulla.` });
    expect(parsePointsCsv('1,2\n3,4,5')).toEqual({ ok: false, error: `Riga 2: '3,4,5' ha 3 valori; ${hint}. Non è stato cambiato nulla.` });
    expect(parsePointsCsv('1,abc')).toEqual({ ok: false, error: `Riga 1: y = 'abc' non è un numero; ${hint}. Non è stato cambiato nulla.` });
    expect(parsePointsCsv('1,2e7')).toEqual({ ok: false, error: 'Riga 1: |y| deve essere al massimo 1e6, trovato 2e7. Non è stato cambiato nulla.' });
    expect(parsePointsCsv('\n\n')).toEqual({ ok: false, error: `Nessun punto trovato: ${hint}. Non è stato cambiato nulla.` });
  });

  it('keeps the CSV format itself locale-independent', () => {
    expect(formatPointsCsv([[0.5, -1.25]])).toBe('0.5,-1.25');
    expect(parsePointsCsv('0.5,-1.25')).toEqual({ ok: true, points: [[0.5, -1.25]] });
  });

  it('refuses a bad JSON file in Italian', () => {
    expect(importJson('[1, 2]')).toEqual({ ok: false, error: 'il file deve contenere un oggetto JSON' });
    expect(importJson('{}')).toEqual({ ok: false, error: 'manca format (atteso ‘ripplet/1’)' });
    expect(importJson('{"format": "svg"}')).toEqual({ ok: false, error: 'format deve essere ‘ripplet/1’, trovato ‘svg’' });
    const file = (extra: string) => `{"format": "ripplet/1", "scheme": {"family": "bspline", "N": 2, "M": 2}, "closed": false, "ends": "free", "controlPoints": [[0, 0], [1, 0], [1, 1]], "level": 3${extra}}`;
    expect(importJson(file(', "closed2": 1'))).toEqual({ ok: false, error: 'closed2: chiave sconosciuta ‘closed2’ dentro il file' });
    expect(importJson(file(', "note": 5'))).toEqual({ ok: false, error: 'note deve essere un testo' });
    expect(importJson(file(', "dilation": 1'))).toEqual({ ok: false, error: 'dilation deve essere almeno 2' });
  });

  it('writes the note on fallen-back ends in Italian, with its reason said there too', () => {
    const design = { ...defaultDesign, closed: false, ends: 'interpolate' as const };
    const computed = {
      mask: new Float64Array([0.5, 1, 0.5]),
      dilation: 2,
      curve: new Float64Array([0, 0, 1, 1]),
      phi: { x: new Float64Array([0]), y: new Float64Array([1]) },
      level: 1,
      endsFallback: 'mask: φ is the box',
      endsFallbackMessage: { key: 'errors.ends.box' },
    };
    const note = (JSON.parse(exportJson(design, computed)) as { note: string }).note;
    expect(note).toBe(
      'Erano richiesti estremi interpolati, ma per questo disegno non sono disponibili (φ è la funzione box, la cui curva è costante a tratti e non può passare per entrambi gli estremi); la curva è stata disegnata, ed è scritta qui, con estremi liberi.',
    );
  });

  it('says in Italian that a saved design is damaged and was set aside', () => {
    const storage = memoryStorage();
    storage.setItem(DESIGNS_KEY, JSON.stringify({ format: 'ripplet/1', designs: [{ name: 'Quadrato', design: { points: 'no' } }] }));
    const listed = listSaved(storage);
    expect(listed.ok).toBe(true);
    if (!listed.ok) return;
    expect(listed.setAside).toHaveLength(1);
    expect(listed.setAside[0]).toMatch(/^il disegno salvato ‘Quadrato’ è danneggiato \(disegno: .+\); è stato messo da parte sotto Danneggiati$/);
  });

  it('says in Italian that the whole list was damaged, and the saved-design refusals', () => {
    const storage = memoryStorage();
    storage.setItem(DESIGNS_KEY, JSON.stringify({ format: 'ripplet/1', designs: 'none' }));
    const listed = listSaved(storage);
    expect(listed.ok && listed.setAside[0]).toMatch(/^i disegni salvati sono danneggiati \(.+\); l’elenco è stato messo da parte sotto Danneggiati e ne è stato iniziato uno nuovo$/);
    expect(saveDesign(storage, '  ', defaultDesign)).toEqual({ ok: false, error: 'il nome di un disegno non può essere vuoto' });
    expect(openDesign(storage, 'Nessuno')).toEqual({ ok: false, error: 'non c’è nessun disegno salvato di nome ‘Nessuno’' });
    expect(deleteDamaged(storage, 'ripplet/designs')).toEqual({ ok: false, error: '‘ripplet/designs’ non è una voce danneggiata' });
  });

  it('refuses a damaged lesson link in Italian', async () => {
    expect(await unpackLesson('***')).toEqual({ ok: false, error: 'la lezione compressa non è in base64url (un link danneggiato o troncato?)' });
    expect(await unpackLesson('AAAA')).toEqual({ ok: false, error: 'la lezione compressa non si decomprime (un link danneggiato o troncato?)' });
  });

  it('tells in Italian that GPP h was raised or lowered to stay in range', () => {
    const s = initialState({ ...defaultDesign, scheme: { family: 'gpp', m: 2, h: 1.5 } });
    const raised = reduce(s, { type: 'design/setParam', name: 'm', value: 4 });
    expect(raised.notices.at(-1)).toMatchObject({ kind: 'info', text: 'h alzato a 3,01 per restare sopra m − 1 = 3' });
  });

  it('refuses a custom mask in Italian', () => {
    expect(customMaskError([1], 2)).toBe('i coefficienti devono essere almeno 2, ce ne sono 1.');
  });

  it('lists a damaged entry in Italian, though its recovery key keeps the English words', () => {
    const storage = memoryStorage();
    storage.setItem(DESIGNS_KEY, JSON.stringify({ format: 'ripplet/1', designs: [{ name: 'Quadrato', design: { points: 'no' } }] }));
    listSaved(storage);
    const damaged = listDamaged(storage);
    expect(damaged.ok && damaged.entries.map((entry) => entry.what)).toEqual(['il disegno salvato ‘Quadrato’']);
    expect(damaged.ok && damaged.entries[0]!.key).toContain(encodeURIComponent("the saved design 'Quadrato'"));
  });

  it('says the sliders’ notes, a link’s missing key and the formula’s name in Italian', () => {
    const fourpoint = { family: 'fourpoint', w: 1 / 16 } as Scheme;
    expect(paramSpecs(fourpoint)[0]!.note).toBe('C¹ dimostrata per 0 < w < (√5 − 1)/8 (Dyn–Gregory–Levin), fino a 0,1927 (Hechler–Mößner–Reif)');
    expect(paramSpecs({ family: 'pitolli', h: 0.5, N: 2, M: 3 } as Scheme).map((spec) => spec.note)).toEqual([
      'totale positività dimostrata per 0 ≤ h ≤ 1 (M = 2: 0 < h < 2, tramite GPP)',
      undefined,
      'solo M = 2 o 3',
    ]);
    expect(FAMILY_KEYS.custom.read((key) => (key === 'M' ? '2' : undefined))).toEqual({ ok: false, error: 'a manca (i coefficienti, per esempio a=-1/16,0,9/16,1,9/16,0,-1/16)' });
    expect(familyOf(fourpoint).formula(fourpoint).name).toBe('schema a quattro punti di Dyn–Levin–Gregory (1987)');
    const custom = { family: 'custom', M: 2, a: [0.5, 1, 0.5] } as Scheme;
    expect(familyOf(custom).formula(custom).name).toBe('maschera personalizzata, 3 coefficienti, M = 2');
  });

  it('refuses an SVG transform it cannot read in Italian', () => {
    expect(parseTransform('rotate(')).toEqual({ ok: false, error: 'la trasformazione “rotate(” non si può leggere' });
  });
});
