import { designsEqual } from '../../state/design';
import { AUTOSAVE_KEY, createAutosave, type Autosave, keepCopy, listSaved, planTabs, readTabEntries, removeTabEntry, type KeyValueStorage, type Startup } from '../../state/persist';
import { sentence } from '../../state/messages';
import { readRecord } from '../../state/storedRecord';
import type { Store } from '../../state/store';
import type { Design, Notice } from '../../state/types';
import { shortTime } from '../format/shortTime';
import type { Dispatch } from '../view';
import { holdTabLock, liveTabs, newTabId } from './liveTabs';
import type { RecoveredDesign } from './recoveryDialog';
import { fileToolsChunk } from '../lazy/chunks';
import { withChunk } from '../lazy/withChunk';
import { t } from '../../i18n/catalog';

export interface TabSession {
  /** This tab's autosave: the design writes save each changed design through it. */
  readonly autosave: Autosave;
  /** Runs `write` on pagehide before the tab's record is marked closed (the design writes' flush). */
  beforeClose(write: () => void): void;
  /** Settles once the start-up look at the other tabs is over: their designs kept, and any offer on screen. */
  readonly checked: Promise<void>;
}

/** What the tab session works with: the store and its dispatch, the browser's storage (null: none), and how the page started. */
export interface TabSessionOptions {
  readonly store: Store;
  readonly dispatch: Dispatch;
  readonly storage: KeyValueStorage | null;
  readonly startup: Startup;
}

/**
 * This tab as one of several: it autosaves under its own key (and the shared last design when its edit is the
 * newest), marks its record closed on pagehide, hears when another tab saves, and at start keeps every gone
 * tab's unsaved design in Saved designs, offering those from the last hour when it opened without a link.
 */
export function connectTabSession(page: Window, { store, dispatch, storage, startup }: TabSessionOptions): TabSession {
  const notify = (kind: Notice['kind'], text: string): void => dispatch({ type: 'notices/notify', kind, text });
  const closing: (() => void)[] = [];
  const beforeClose = (write: () => void): void => void closing.push(write);
  // Without storage the startup notice has said that nothing is saved: no write is tried, no fault repeated. An
  // embed keeps its work in memory and is no tab of the user's: it hears nothing of the other tabs.
  if (storage === null || store.getState().view.embed) {
    page.addEventListener('pagehide', () => closing.forEach((write) => write()));
    return { autosave: createAutosave(storage, { delayMs: 400 }), beforeClose, checked: Promise.resolve() };
  }
  const tab = newTabId(page);
  holdTabLock(page, tab);
  const autosave = createAutosave(storage, { delayMs: 400, tab, onFault: (fault) => notify('warning', fault.error) });
  // A design from storage is this tab's to keep from now on; a link's is in the link until it is edited.
  if (!startup.fromLink) autosave.adopt(startup.design, startup.editedAt);

  // Another tab's save is told once, until this tab's design changes again.
  let lastDesign: Design = store.getState().design;
  const told = new Set<string>();
  store.subscribe((state) => {
    if (state.design === lastDesign) return;
    lastDesign = state.design;
    told.clear();
  });
  page.addEventListener('pagehide', () => {
    for (const write of closing) write();
    autosave.close();
  });
  page.addEventListener('pageshow', (event) => {
    if (event.persisted) autosave.reopen();
  });
  page.addEventListener('storage', (event) => {
    if (event.key !== AUTOSAVE_KEY || event.newValue === null) return;
    const read = readRecord(event.newValue, 'the autosave');
    if (!read.ok || read.record.tab === tab || told.has(read.record.tab)) return;
    if (designsEqual(read.record.design, store.getState().design)) return;
    told.add(read.record.tab);
    notify('info', t('notices.otherTab', { time: shortTime(read.record.at) }));
  });

  const checked = liveTabs(page).then((live) => new Promise<void>((done) => keepGoneTabs(live, done)));
  function keepGoneTabs(live: Awaited<ReturnType<typeof liveTabs>>, done: () => void): void {
    const now = Date.now();
    const entries = readTabEntries(storage, now);
    if (!entries.ok) return done();
    for (const text of entries.setAside) notify('warning', sentence(text));
    const saved = listSaved(storage);
    if (saved.ok) for (const text of saved.setAside) notify('warning', sentence(text));
    const plan = planTabs(entries.entries, { self: tab, live, opened: startup.design, saved: saved.ok ? saved.entries.map((e) => e.design) : [], now });
    // A gone tab whose design this tab opened (a reload, say) is carried on by this tab's own record.
    const carried = plan.remove.filter((entry) => designsEqual(entry.record.design, startup.design));
    if (carried.length > 0) autosave.adopt(startup.design, Math.max(...carried.map((entry) => entry.record.at)));
    for (const entry of plan.remove) removeTabEntry(storage, entry.key);
    const kept: (RecoveredDesign & { readonly offered: boolean })[] = [];
    for (const entry of plan.keep) {
      const copy = keepCopy(storage, t('notices.unsavedTab', { time: shortTime(entry.record.at, now) }), entry.record.design);
      if (!copy.ok) {
        notify('warning', t('notices.notKept', { error: copy.error }));
        continue;
      }
      for (const text of copy.setAside) notify('warning', sentence(text));
      removeTabEntry(storage, entry.key);
      kept.push({ name: copy.name, design: entry.record.design, offered: plan.offer.includes(entry) });
    }
    const offered = startup.fromLink ? [] : kept.filter((k) => k.offered);
    const quiet = kept.filter((k) => !offered.includes(k));
    if (quiet.length > 0) notify('info', t('notices.keptTabs', { count: quiet.length, names: quiet.map((k) => `'${k.name}'`).join(', ') }));
    if (offered.length === 0) return done();
    // The dialog's code comes with Saved designs' (toolbar/fileTools.ts), where the designs it offers are kept.
    const failed = (text: string): void => {
      notify('warning', t('notices.closedTabsSaved', { text }));
      done();
    };
    withChunk(fileToolsChunk, t('notices.reopenOffer'), failed, ({ showRecoveryDialog }) => {
      showRecoveryDialog(page.document.body, offered, {
        storage,
        notify,
        load: (design, name) => {
          dispatch({ type: 'design/load', design });
          notify('info', t('notices.opened', { name }));
        },
      });
      done();
    });
  }
  return { autosave, beforeClose, checked };
}
