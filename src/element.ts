// element.js: <ripplet-editor>, a live editor in any page without an iframe (docs/embed.md). Loading this module
// defines the element; the npm package gives it as ripplet/element.
import { activateLocale } from './i18n/locales';
import { defineRippletEditor, RippletEditor } from './ui/element/rippletEditor';

export type { RippletEditorElement, RippletEditorEventMap, RippletState } from './ui/element/api';
export { defineRippletEditor, RippletEditor };

// Its words arrive before it is defined: an element built earlier would show keys, not English.
await activateLocale('en');
defineRippletEditor();
