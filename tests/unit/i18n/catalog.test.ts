import { afterEach, describe, expect, it } from 'vitest';
import { t, useCatalog, type MessageKey } from '../../../src/i18n/catalog';
import { en } from '../../../src/i18n/en';

afterEach(() => useCatalog('en', en));

describe('t', () => {
  it('reads the active catalog and falls back to English for a missing key', () => {
    useCatalog('it', {});
    expect(t('app.name')).toBe('Ripplet');
  });

  it('takes a private-use tag (the pseudo-locale) with English number and plural rules', () => {
    useCatalog('x-pseudo', {}, (text) => `[${text}]`);
    expect(t('app.name')).toBe('[Ripplet]');
  });

  it('fills {name} and picks the plural form by Intl.PluralRules', () => {
    const key = 'app.name' as MessageKey;
    useCatalog('en', { [key]: { one: '{count} point', other: '{count} points' } });
    expect(t(key, { count: 1 })).toBe('1 point');
    expect(t(key, { count: 1200 })).toBe('1,200 points');
    useCatalog('fr', { [key]: { one: '{count} point', other: '{count} points' } });
    expect(t(key, { count: 1.5 })).toBe('1,5 point');
  });
});
