// Keeping the user's work in browser storage: each tab's autosave and the shared last design, the named
// designs, the damaged values set aside, and the startup choice between them and a share link. Every storage
// fault comes back as a warning result; nothing here throws.

export { createAutosave, readLastDesign, AUTOSAVE_KEY, type Autosave } from './autosave';
export { listDesigns, listSaved, saveDesign, renameDesign, deleteDesign, openDesign, keepCopy, isSaved, DESIGNS_KEY } from './savedDesigns';
export { listDamaged, deleteDamaged, RECOVERY_PREFIX, type DamagedEntry } from './recovery';
export { startupDesign, type Startup } from './startup';
export { readTabEntries, removeTabEntry, TAB_PREFIX, type TabEntry } from './tabs/records';
export { planTabs, OFFER_MS, type TabPlan } from './tabs/plan';
export type { KeyValueStorage } from './storage';
