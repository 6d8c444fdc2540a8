import { formatNumber } from '../numberText';
import type { ExtraKey } from './extraKey';
import { readError, readNumber, readOk } from './read';

/** Most h values a sweep link may list. */
export const MAX_SWEEP = 8;

/** sweep=0.75,0.5,0.25: the h values drawn as overlays. */
export const sweepKey: ExtraKey<readonly number[]> = {
  read(text) {
    const parts = text.split(',');
    if (parts.length > MAX_SWEEP) return readError(`sweep lists ${parts.length} values; at most ${MAX_SWEEP}`);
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
  open: (value) => ({ actions: [{ type: 'lessons/setSweep', sweep: value ?? null }] }),
};
