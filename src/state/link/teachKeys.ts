import { quoted } from '../messages';
import { bBasisIntervalError } from '../teach/analysis';
import type { ExtraKey } from './extraKey';
import { shownPart } from './figureKey';
import { readError, readOk } from './read';
import { MAX_ITERATION_LEVEL } from '../../core/budgets';
import { t } from '../../i18n/catalog';

/** A flag key: 1 shows the view; a link without the key leaves it as it is. */
function flagKey(name: string, shown: (state: Parameters<ExtraKey<true>['current']>[0]) => boolean, on: ExtraKey<true>['open']): ExtraKey<true> {
  return {
    read: (text) => (text === '1' ? readOk(true) : readError(t('refuse.link.flag', { name, text: quoted(text) }))),
    write: () => '1',
    current: (state) => (shown(state) ? true : undefined),
    open: on,
  };
}

const ITER = /^(\d{1,2})\/(\d{1,2})$/;

/** iter=2/3: the iterations shown, at level 2 of 0 … 3. */
export const iterationsKey: ExtraKey<{ readonly level: number; readonly last: number }> = {
  read(text) {
    const match = ITER.exec(text);
    const level = Number(match?.[1]);
    const last = Number(match?.[2]);
    if (match === null || last < 1 || last > MAX_ITERATION_LEVEL || level > last) {
      return readError(t('refuse.link.iter', { max: String(MAX_ITERATION_LEVEL), text: quoted(text) }));
    }
    return readOk({ level, last });
  },
  write: ({ level, last }) => `${level}/${last}`,
  current(state) {
    const { shown, level, last } = state.teach.lessons.iterations;
    const figure = shownPart(state)?.iterations;
    if (!shown || (figure != null && figure.last === last && level === last)) return undefined;
    return { level, last };
  },
  open: (value) => ({
    actions: value === undefined ? [] : [{ type: 'lessons/showIterations', shown: true, last: value.last }, { type: 'lessons/setLevel', level: value.level }],
  }),
};

/** cascade=1: the cascade view of φ. */
export const cascadeKey = flagKey('cascade', (state) => state.teach.lessons.cascade, (value) => ({ actions: value === undefined ? [] : [{ type: 'lessons/showCascade', shown: true }] }));

/** comb=1: the curvature comb on the curve. */
export const combKey = flagKey('comb', (state) => state.teach.shape.comb, (value) => ({ actions: value === undefined ? [] : [{ type: 'shape/setComb', on: true }] }));

/** bbasis=0,4: the blending B-basis drawn on [α, β]. */
export const bBasisKey: ExtraKey<readonly [number, number]> = {
  read(text) {
    const parts = text.split(',');
    const [alpha, beta] = parts.map((part) => Number(part.trim()));
    if (parts.length !== 2 || parts.some((part) => part.trim() === '')) return readError(t('refuse.link.bbasis', { text: quoted(text) }));
    const error = bBasisIntervalError(alpha!, beta!);
    return error === null ? readOk([alpha!, beta!] as const) : readError(`bbasis: ${error.replace(/\.$/, '')}`);
  },
  write: ([alpha, beta]) => `${alpha},${beta}`,
  current(state) {
    const { on, alpha, beta } = state.teach.analysis.bbasis;
    const figure = shownPart(state)?.analysis.bbasis;
    if (!on || (figure !== undefined && figure.alpha === alpha && figure.beta === beta)) return undefined;
    return [alpha, beta];
  },
  open: (value) => ({ actions: value === undefined ? [] : [{ type: 'analysis/setBBasis', on: true, alpha: value[0], beta: value[1] }] }),
};
