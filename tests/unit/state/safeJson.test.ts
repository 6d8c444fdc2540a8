import { afterEach, describe, expect, it } from 'vitest';
import { activateLocale } from '../../../src/i18n/locales';
import { parseUntrustedJson } from '../../../src/state/safeJson';

afterEach(() => activateLocale('en'));

const error = (result: { ok: true } | { ok: false; error: string }): string => (result.ok ? '' : result.error);
const nested = (depth: number): string => `${'{"a":'.repeat(depth)}1${'}'.repeat(depth)}`;

describe('untrusted JSON refused in the page’s language', () => {
  it('in English', () => {
    expect(error(parseUntrustedJson(nested(80), 1e6, 'the file'))).toMatch(/^the file is nested more than \d+ levels deep at a\.a/);
    expect(error(parseUntrustedJson('{"__proto__": 1}', 1e6, 'the file'))).toBe("the file has a forbidden key '__proto__' at the top level");
  });

  it('in Italian', async () => {
    await activateLocale('it');
    expect(error(parseUntrustedJson(nested(80), 1e6, 'il file'))).toMatch(/^il file è annidato per più di \d+ livelli in a\.a/);
    expect(error(parseUntrustedJson('{"__proto__": 1}', 1e6, 'il file'))).toBe("il file ha una chiave vietata '__proto__' in primo livello");
    expect(error(parseUntrustedJson('{', 1e6, 'il file'))).toMatch(/^il file non è JSON: /);
  });
});
