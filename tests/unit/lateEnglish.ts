// The lazy chunks bring their English with them (src/i18n/late.ts); a unit test imports their modules directly.
import '../../src/i18n/late';
