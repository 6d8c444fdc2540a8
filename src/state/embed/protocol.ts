import { t } from '../../i18n/catalog';
import { currentExtras, stateLink } from '../link/link';
import { EXTRA_NAMES, extraKey } from '../link/extras';
import { FAMILY_KEYS } from '../link/schemeKeys';
import { quoted } from '../messages';
import type { Action, AppState } from '../types';
import { patchActions, readPatch } from './designPatch';

/*
 * The embed's message protocol (docs/embed.md): a host page and the app in its frame exchange plain objects
 * { type: 'ripplet:…', version, … }. This module reads what the host sends and writes what the app answers;
 * who may talk (the parent window, the allowed origins) is the window listener's (ui/embed/messageBridge.ts).
 */

export const PROTOCOL_VERSION = 1;

/** A message the host may send: a correlation id it chose, echoed in the reply. */
export type HostMessage =
  | { readonly kind: 'get'; readonly id?: string | number }
  | { readonly kind: 'set'; readonly id?: string | number; readonly design: unknown };

/** What a host message is to the app: one of its own, one it refuses (with why), or another library's (ignored). */
export type ReadMessage = HostMessage | { readonly kind: 'refused'; readonly id?: string | number; readonly type: string; readonly reason: string } | { readonly kind: 'other' };

const isRecord = (value: unknown): value is Record<string, unknown> => typeof value === 'object' && value !== null && !Array.isArray(value);

/** Reads a message event's data. Anything that is not { type: 'ripplet:…' } belongs to someone else. */
export function readHostMessage(data: unknown): ReadMessage {
  if (!isRecord(data) || typeof data.type !== 'string' || !data.type.startsWith('ripplet:')) return { kind: 'other' };
  const { type } = data;
  const id = typeof data.id === 'string' || typeof data.id === 'number' ? data.id : undefined;
  const withId = id === undefined ? {} : { id };
  const refuse = (reason: string): ReadMessage => ({ kind: 'refused', type, reason, ...withId });
  if (data.version !== undefined && data.version !== PROTOCOL_VERSION) {
    return refuse(t('embedApi.version', { version: quoted(String(data.version)), spoken: String(PROTOCOL_VERSION) }));
  }
  if (type === 'ripplet:get') return { kind: 'get', ...withId };
  if (type === 'ripplet:set') {
    // The design in a field of its own, or the message's other fields themselves.
    const { type: _type, version: _version, id: _id, ...fields } = data;
    const design = Object.hasOwn(data, 'design') ? data.design : fields;
    return { kind: 'set', design, ...withId };
  }
  return refuse(t('embedApi.unknownType', { type: quoted(type, 40) }));
}

/** The design and the view as a host reads them: the names ripplet:set takes, and the link's own keys. */
export interface EmbedState {
  readonly design: Readonly<Record<string, unknown>>;
  readonly view: Readonly<Record<string, unknown>>;
  /** The share link of what is shown (a side-by-side design's second scheme is in it, as compare=…) ('#family=…'): the app's address plus this opens the same. */
  readonly link: string;
}

export function embedState(state: AppState): EmbedState {
  const { scheme, points, closed, ends, level } = state.design;
  const params = Object.fromEntries(FAMILY_KEYS[scheme.family].keys.flatMap((key) => {
    const value = (scheme as unknown as Record<string, unknown>)[key];
    return value === undefined ? [] : [[key, Array.isArray(value) ? [...value] : value]];
  }));
  const design: Record<string, unknown> = { scheme: scheme.family, ...params, points: points.map(([x, y]) => [x, y]), closed, ends, level };
  const extras = currentExtras(state);
  const view: Record<string, unknown> = { figure: extras.fig ?? null, present: state.view.present, embed: state.view.embed };
  for (const name of EXTRA_NAMES) {
    const value = extras[name];
    if (name !== 'fig' && value !== undefined) view[name] = extraKey(name).write(value);
  }
  return { design, view, link: stateLink(state) };
}

/** What the app does with a host's ripplet:set: its actions (one undo step), or the reason it refuses it. */
export function setActions(state: AppState, design: unknown): { readonly ok: true; readonly actions: Action[] } | { readonly ok: false; readonly reason: string } {
  const patch = readPatch(state, design);
  return patch.ok ? { ok: true, actions: patchActions(state, patch) } : { ok: false, reason: patch.error };
}

/** An app message: the type, the version, and its fields. */
export function appMessage(type: 'ready' | 'state' | 'changed' | 'error', fields: object = {}): Record<string, unknown> {
  return { type: `ripplet:${type}`, version: PROTOCOL_VERSION, ...fields };
}
