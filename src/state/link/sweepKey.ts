import { drawableSweep } from '../figures/sweep';
import { formatNumber } from '../numberText';
import type { ExtraKey } from './extraKey';
import { readError, readNumber, readOk } from './read';
import { t } from '../../i18n/catalog';
import { MAX_SWEEP } from '../../core/budgets';

/** sweep=0.75,0.5,0.25: the h values drawn as overlays. */
export const sweepKey: ExtraKey<readonly number[]> = {
  read(text) {
    const parts = text.split(',');
    if (parts.length > MAX_SWEEP) return readError(t('refuse.link.sweepCount', { count: String(parts.length), max: String(MAX_SWEEP) }));
    const values: number[] = [];
    for (const [index, part] of parts.entries()) {
      const read = readNumber(`sweep: value ${index + 1}`, part.trim());
      if (!read.ok) return read;
      values.push(read.value + 0);
    }
    return readOk(values);
  },
  write: (values) => values.map(formatNumber).join(','),
  current: (state) => state.teach.lessons.sweep ?? undefined,
  open(value, state) {
    if (value === undefined) return { actions: [{ type: 'lessons/setSweep', sweep: null }] };
    const { kept, dropped } = drawableSweep(state.design.scheme, value);
    const actions = [{ type: 'lessons/setSweep', sweep: kept.length === 0 ? null : kept } as const];
    if (dropped.length === 0) return { actions };
    const listed = dropped.map(formatNumber).join(', ');
    const warning = kept.length === 0 ? t('link.sweepDropped', { listed }) : t('link.sweepKept', { listed, kept: kept.map(formatNumber).join(', ') });
    return { actions, warning };
  },
};
