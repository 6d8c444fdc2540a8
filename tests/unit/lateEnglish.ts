// The app loads its English before it builds a view (i18n/locales.ts); the lazy chunks bring theirs with them
// (src/i18n/late.ts), and a unit test imports their modules directly.
import { activateLocale } from '../../src/i18n/locales';
import '../../src/i18n/late';

await activateLocale('en');
