import { checkExpression } from '../../core/index';
import { quoted } from '../messages';
import { formatNumber } from '../numberText';
import { intervalError, isPreset, PRESETS } from '../teach/analysis';
import type { ExtraKey } from './extraKey';
import { shownPart } from './figureKey';
import { readError, readNumber, readOk, type Read } from './read';
import { MAX_EXPRESSION_LENGTH } from '../../core/budgets';
import { t } from '../../i18n/catalog';
import { coreErrorText } from '../../i18n/coreErrors';

const PRESET_NAMES = Object.keys(PRESETS).join(', ');
/** Function mode off, in a link to a figure that turns it on. */
const OFF = 'off';

/**
 * fn=paper10, fn=sin(x)*x, fn=off: Function mode on, with a preset test function (by name) or f(x) as typed. The
 * expression is percent-encoded, since it may hold '&', '=' or '#'.
 */
export const functionKey: ExtraKey<string> = {
  read(text) {
    if (isPreset(text) || text === OFF) return readOk(text);
    if (text.length > MAX_EXPRESSION_LENGTH) return readError(t('refuse.link.fnLength', { length: String(text.length), max: String(MAX_EXPRESSION_LENGTH) }));
    const check = checkExpression(text);
    return check.ok ? readOk(text) : readError(t('refuse.link.fn', { presets: PRESET_NAMES, error: coreErrorText(check.error).replace(/\.$/, '') }));
  },
  write: (value) => encodeURIComponent(value),
  current(state) {
    const { functionMode, preset, expression } = state.teach.analysis;
    const figure = shownPart(state)?.analysis.operator;
    // What the open figure shows by itself needs no key: fig= says it; fn=off says that its S f was turned off.
    if (!functionMode) return figure === undefined ? undefined : OFF;
    if (preset !== null && figure?.preset === preset) return undefined;
    return preset ?? expression;
  },
  open(value) {
    if (value === undefined) return { actions: [] };
    if (value === OFF) return { actions: [{ type: 'analysis/setFunctionMode', on: false }] };
    return {
      actions: [
        { type: 'analysis/setFunctionMode', on: true },
        isPreset(value) ? { type: 'analysis/setPreset', preset: value } : { type: 'analysis/setExpression', expression: value },
      ],
    };
  },
};

/** Reads "a,b": two finite numbers, each named in the message. */
function readPair(name: string, text: string, names: readonly [string, string]): Read<readonly [number, number]> {
  const parts = text.split(',');
  if (parts.length !== 2) return readError(t('refuse.link.pair', { name, a: names[0], b: names[1], text: quoted(text) }));
  const a = readNumber(`${name}: ${names[0]}`, parts[0]!.trim());
  if (!a.ok) return a;
  const b = readNumber(`${name}: ${names[1]}`, parts[1]!.trim());
  if (!b.ok) return b;
  return readOk([a.value + 0, b.value + 0] as const);
}

/** interval=-6,6: the interval [a, b] on which Function mode draws S f. */
export const intervalKey: ExtraKey<readonly [number, number]> = {
  read(text) {
    const pair = readPair('interval', text, ['a', 'b']);
    if (!pair.ok) return pair;
    const error = intervalError(pair.value[0], pair.value[1]);
    return error === null ? pair : readError(`interval: ${error.replace(/\.$/, '')}`);
  },
  write: ([a, b]) => `${formatNumber(a)},${formatNumber(b)}`,
  current(state) {
    const { functionMode, interval } = state.teach.analysis;
    const figure = shownPart(state)?.analysis.operator?.interval;
    if (!functionMode || (figure !== undefined && figure[0] === interval[0] && figure[1] === interval[1])) return undefined;
    return interval;
  },
  open: (value) => ({ actions: value === undefined ? [] : [{ type: 'analysis/setInterval', interval: value }] }),
};
