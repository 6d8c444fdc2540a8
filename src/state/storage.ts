import type { Result } from './result';
import { t } from '../i18n/catalog';

/** The part of the Web Storage API the app uses, so that tests can pass a fake. */
export type KeyValueStorage = Pick<Storage, 'getItem' | 'setItem' | 'removeItem' | 'key' | 'length'>;

const unavailable = (): string => t('storage.unavailable');

/** A warning for a storage fault, in words a user can act on. */
export function faultText(error: unknown, doing: string): string {
  const name = error instanceof Error || (typeof error === 'object' && error !== null && 'name' in error) ? String((error as { name: unknown }).name) : '';
  if (name === 'QuotaExceededError' || name === 'NS_ERROR_DOM_QUOTA_REACHED') {
    return t('storage.full', { doing });
  }
  if (name === 'SecurityError') return t('storage.blocked', { doing });
  return name === '' ? t('storage.failed', { doing }) : t('storage.failedNamed', { doing, name });
}

/** The stored text under key (null when there is none), or a warning; never throws. */
export function readItem(storage: KeyValueStorage | null, key: string): Result<{ readonly text: string | null }> {
  if (storage === null) return { ok: false, error: unavailable() };
  try {
    return { ok: true, text: storage.getItem(key) };
  } catch (error) {
    return { ok: false, error: faultText(error, t('storage.reading', { key })) };
  }
}

/** Stores text under key, or says why it could not (`doing` names the work in the message); never throws. */
export function writeItem(storage: KeyValueStorage | null, key: string, text: string, doing = t('storage.writing', { key })): Result {
  if (storage === null) return { ok: false, error: unavailable() };
  try {
    storage.setItem(key, text);
    return { ok: true };
  } catch (error) {
    return { ok: false, error: faultText(error, doing) };
  }
}

/** Removes the key, or says why it could not; never throws. */
export function removeItem(storage: KeyValueStorage | null, key: string): Result {
  if (storage === null) return { ok: false, error: unavailable() };
  try {
    storage.removeItem(key);
    return { ok: true };
  } catch (error) {
    return { ok: false, error: faultText(error, t('storage.removing', { key })) };
  }
}

/** Every stored key that starts with prefix, sorted; never throws. */
export function keysWithPrefix(storage: KeyValueStorage | null, prefix: string): Result<{ readonly keys: readonly string[] }> {
  if (storage === null) return { ok: false, error: unavailable() };
  try {
    const keys: string[] = [];
    for (let i = 0; i < storage.length; i++) {
      const key = storage.key(i);
      if (key !== null && key.startsWith(prefix)) keys.push(key);
    }
    return { ok: true, keys: keys.sort() };
  } catch (error) {
    return { ok: false, error: faultText(error, t('storage.listing', { prefix })) };
  }
}
