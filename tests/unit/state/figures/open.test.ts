import { afterEach, describe, expect, it } from 'vitest';
import { activateLocale } from '../../../../src/i18n/locales';
import { initialState } from '../../../../src/state/defaults';
import { reduce } from '../../../../src/state/reducer';

afterEach(() => activateLocale('en'));

describe('opening a figure that does not exist', () => {
  it('says so in English, and in Italian', async () => {
    expect(reduce(initialState(), { type: 'figures/open', figure: 'nope' }).notices.at(-1)?.text).toBe("There is no figure 'nope'.");
    await activateLocale('it');
    expect(reduce(initialState(), { type: 'figures/open', figure: 'nope' }).notices.at(-1)?.text).toBe("Non esiste la figura 'nope'.");
    expect(reduce(initialState(), { type: 'figures/open', figure: 'pitolli-6', part: 9 }).notices.at(-1)?.text).toBe("Non esiste la figura 'pitolli-6' con la parte 9.");
  });
});
