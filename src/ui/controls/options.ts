import type { Ends, Level } from '../../state/types';
import { t } from '../../i18n/catalog';
import { MAX_LEVEL_OPTION } from '../../core/budgets';

/** The Level selector's option values: 'auto', then '0' … '10'. */
export const LEVEL_OPTIONS: readonly string[] = [
  'auto',
  ...Array.from({ length: MAX_LEVEL_OPTION + 1 }, (_, level) => String(level)),
];

/** The level an option value names, or null for a value the selector does not offer. */
export function levelFromOption(value: string): Level | null {
  if (value === 'auto') return 'auto';
  const level = Number(value);
  return /^\d+$/.test(value) && level <= MAX_LEVEL_OPTION ? level : null;
}

/** The option that shows a level; a level above the selector's range is shown as its highest option. */
export function optionForLevel(level: Level): string {
  if (level === 'auto') return 'auto';
  return String(Math.min(MAX_LEVEL_OPTION, Math.max(0, Math.round(level))));
}

/** The Ends selector's options: free ends, or a curve that passes through the first and last points. */
export const endsOptions = (): readonly { readonly value: Ends; readonly label: string }[] => [
  { value: 'free', label: t('controls.ends.free') },
  { value: 'interpolate', label: t('controls.ends.interpolate') },
];

/** The end condition an option value names, or null. */
export function endsFromOption(value: string): Ends | null {
  return value === 'free' || value === 'interpolate' ? value : null;
}
