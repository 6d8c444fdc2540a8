/*
 * How the page is shown, apart from the design: present=1 (presentation mode) and embed=1 (editor and sliders only,
 * for an <iframe>). These keys ride along in the share link but belong to no design: they are split off before the
 * link is read (parseLink never sees them), and are never saved with a design, an autosave or a file.
 */
import type { ShowView } from './view/show';
import { langKey } from './link/langKey';
import { readOrigins } from './embed/origins';
import { t } from '../i18n/catalog';

export interface ViewOptions {
  readonly present: boolean;
  readonly embed: boolean;
  /** origin=https://a.example,https://b.example: the only pages whose messages an embed accepts (embed/origins.ts). */
  readonly origin?: readonly string[];
}

export const DEFAULT_VIEW: ViewOptions = Object.freeze({ present: false, embed: false });

/** The state's view: the modes, and what presentation mode projects (show=…, a link key of its own: link/showKey.ts). */
export interface ViewState extends ViewOptions {
  /** The views the lecturer chose; null: what the open figure is about (view/show.ts). */
  readonly show: readonly ShowView[] | null;
  /** The language the link asks for (lang=it), or null: the browser's languages decide (i18n/locales.ts). */
  readonly lang: string | null;
}

export const DEFAULT_VIEW_STATE: ViewState = Object.freeze({ ...DEFAULT_VIEW, show: null, lang: null });

export type ViewKey = keyof ViewOptions;
type SwitchKey = 'present' | 'embed';
const SWITCH_KEYS: readonly SwitchKey[] = ['present', 'embed'];
const VIEW_KEYS: readonly ViewKey[] = [...SWITCH_KEYS, 'origin'];

const isViewKey = (key: string): key is ViewKey => (VIEW_KEYS as readonly string[]).includes(key);

/** The key of a "key=value" part, decoded; the raw text when it cannot be decoded. */
function keyOf(part: string): string {
  const raw = part.slice(0, part.includes('=') ? part.indexOf('=') : part.length);
  try {
    return decodeURIComponent(raw).trim();
  } catch {
    return raw;
  }
}

/** A link split into its view keys and everything else. */
export interface SplitLink {
  readonly view: ViewOptions;
  /** The link without its view keys, '#' kept; '' when nothing else was in it. */
  readonly rest: string;
  /** What was wrong with a view key (its default is used instead), or null. */
  readonly error: string | null;
  /** A link that holds nothing but lang= (#lang=it) chooses the page's language and leaves the design alone. */
  readonly lang?: string;
}

/** Splits the view keys off a link (with or without '#'): present and embed take 1 or 0. */
export function splitViewOptions(hash: string): SplitLink {
  const view: { -readonly [K in keyof ViewOptions]: ViewOptions[K] } = { ...DEFAULT_VIEW };
  const rest: string[] = [];
  let error: string | null = null;
  for (const part of hash.replace(/^#/, '').split('&')) {
    const key = keyOf(part);
    if (!isViewKey(key)) {
      if (part !== '') rest.push(part);
      continue;
    }
    const value = part.slice(part.indexOf('=') + 1).trim();
    if (key === 'origin') {
      const origins = readOrigins(part.includes('=') ? value : '');
      if (origins.ok) view.origin = origins.value;
      else error ??= origins.error;
      continue;
    }
    if (part.includes('=') && (value === '1' || value === '0')) view[key] = value === '1';
    else error ??= t('refuse.link.view', { key, text: part.includes('=') ? value.slice(0, 24) : '' });
  }
  if (rest.length > 0 && rest.every((part) => keyOf(part) === 'lang')) {
    const read = langKey.read(part(rest[rest.length - 1]!));
    return read.ok ? { view, rest: '', error, lang: read.value } : { view, rest: '', error: error ?? read.error };
  }
  return { view, rest: rest.length === 0 ? '' : `#${rest.join('&')}`, error };
}

function part(pair: string): string {
  const value = pair.slice(pair.indexOf('=') + 1);
  try {
    return decodeURIComponent(value);
  } catch {
    return value;
  }
}

/** The link with its view keys replaced by view's: the other keys as they were, then present=1, embed=1 and origin=… if set. */
export function withViewOptions(hash: string, view: ViewOptions): string {
  const { rest } = splitViewOptions(hash);
  const keys = SWITCH_KEYS.filter((key) => view[key]).map((key) => `${key}=1`);
  if (view.origin !== undefined && view.origin.length > 0) keys.push(`origin=${view.origin.join(',')}`);
  if (keys.length === 0) return rest;
  return rest === '' ? `#${keys.join('&')}` : `${rest}&${keys.join('&')}`;
}
