import { afterEach, describe, expect, it } from 'vitest';
import { activateLocale } from '../../../src/i18n/locales';
import { readLessonText, validateLesson } from '../../../src/state/course/schema';
import { initialState } from '../../../src/state/defaults';
import { parseUntrustedJson } from '../../../src/state/safeJson';
import { reduce } from '../../../src/state/reducer';

afterEach(() => activateLocale('en'));

const error = (result: { ok: true } | { ok: false; error: string }): string => (result.ok ? '' : result.error);
const nested = (depth: number): string => `${'{"a":'.repeat(depth)}1${'}'.repeat(depth)}`;

describe("state's refusals in the page's language", () => {
  it('in English, as before', () => {
    expect(error(validateLesson({ format: 'ripplet-lesson/1', title: 'T', steps: [] }))).toBe('steps: a lesson needs at least one step');
    expect(error(parseUntrustedJson(nested(80), 1e6, 'the file'))).toMatch(/^the file is nested more than \d+ levels deep at a\.a/);
    const state = reduce(initialState(), { type: 'figures/open', figure: 'nope' });
    expect(state.notices.at(-1)?.text).toBe("There is no figure 'nope'.");
  });

  it('in Italian: a lesson file, deep JSON and a figure that does not exist', async () => {
    await activateLocale('it');
    expect(error(validateLesson({ format: 'ripplet-lesson/1', title: 'T', steps: [] }))).toBe('steps: una lezione richiede almeno un passo');
    expect(error(validateLesson({ format: 'ripplet-lesson/1', title: 7, steps: [] }))).toBe('title: il titolo della lezione deve essere un testo');
    expect(error(readLessonText('x'.repeat(2 ** 23 + 1)))).toMatch(/^il file è lungo 8388609 caratteri; una lezione ne ha al massimo \d+$/);
    expect(error(parseUntrustedJson(nested(80), 1e6, 'il file'))).toMatch(/^il file è annidato per più di \d+ livelli in a\.a/);
    const state = reduce(initialState(), { type: 'figures/open', figure: 'nope' });
    expect(state.notices.at(-1)?.text).toBe("Non esiste la figura 'nope'.");
  });
});
