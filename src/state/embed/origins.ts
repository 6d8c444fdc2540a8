import { t } from '../../i18n/catalog';
import { quoted } from '../messages';
import type { Read } from '../link/read';
import { MAX_ORIGINS } from '../../core/budgets';

/** The origin of an http(s) address given as just its origin ("https://course.example"), or null. */
function originOf(text: string): string | null {
  let url: URL;
  try {
    url = new URL(text);
  } catch {
    return null;
  }
  if (url.protocol !== 'https:' && url.protocol !== 'http:') return null;
  return url.origin === text ? url.origin : null;
}

/**
 * The origin= view key: the pages (by origin, comma separated) whose messages an embed accepts, as in
 * origin=https://course.example,https://mirror.example. Each must be a bare origin: scheme, host and port.
 */
export function readOrigins(text: string): Read<readonly string[]> {
  let decoded: string;
  try {
    decoded = decodeURIComponent(text);
  } catch {
    return { ok: false, error: t('embedApi.originEncoding', { text: quoted(text.slice(0, 40)) }) };
  }
  const parts = decoded.split(',').map((part) => part.trim()).filter((part) => part !== '');
  if (parts.length === 0) return { ok: false, error: t('embedApi.originEmpty') };
  if (parts.length > MAX_ORIGINS) return { ok: false, error: t('embedApi.originCount', { count: String(parts.length), max: String(MAX_ORIGINS) }) };
  const origins: string[] = [];
  for (const part of parts) {
    const origin = originOf(part);
    if (origin === null) return { ok: false, error: t('embedApi.originShape', { text: quoted(part.slice(0, 60)) }) };
    if (!origins.includes(origin)) origins.push(origin);
  }
  return { ok: true, value: origins };
}

/** Whether a message from `origin` may be read: any origin when the link restricts none. */
export function originAllowed(allowed: readonly string[] | undefined, origin: string): boolean {
  return allowed === undefined || allowed.includes(origin);
}
