// Keeping the user's work in browser storage: the autosave, the named designs, and the startup choice between
// them and a share link. Every storage fault comes back as a warning result; nothing here throws.

export { createAutosave, AUTOSAVE_KEY, type Autosave } from './autosave';
export { listDesigns, saveDesign, renameDesign, deleteDesign, openDesign, DESIGNS_KEY } from './savedDesigns';
export { startupDesign, type Startup } from './startup';
export type { KeyValueStorage } from './storage';
