import type { ExtraKey, SomeExtraKey } from './extraKey';
import { figureKey } from './figureKey';
import { functionKey, intervalKey } from './functionKeys';
import { langKey } from './langKey';
import { showKey } from './showKey';
import { sweepKey } from './sweepKey';
import { bBasisKey, cascadeKey, combKey, iterationsKey } from './teachKeys';
import { lessonKey, stepKey } from '../course/lessonKeys';

/**
 * THE list of the link's view-only keys: each is read, written and opened by its declaration, in this order
 * (a figure first, since it resets the sweep; then the sweep). To add a key (present=1, embed=1, compare=…),
 * write its ExtraKey and name it here; the parser, the address bar, Copy link and every way a link is opened
 * pick it up. These keys never enter the design.
 */
export const EXTRA_KEYS = {
  fig: figureKey,
  sweep: sweepKey,
  // After the figure, which sets them too: each says what is shown now, on the left (first) panel.
  fn: functionKey,
  interval: intervalKey,
  iter: iterationsKey,
  cascade: cascadeKey,
  bbasis: bBasisKey,
  comb: combKey,
  show: showKey,
  lang: langKey,
  // Last: where in a lesson this state stands (state/course/); a step's own state never holds them.
  lesson: lessonKey,
  step: stepKey,
} as const satisfies Record<string, SomeExtraKey>;

export type ExtraName = keyof typeof EXTRA_KEYS;
type ValueOf<K> = K extends ExtraKey<infer T> ? T : never;

/** What a link holds besides the design, by key; an absent key is left out. */
export type LinkExtras = { readonly [K in ExtraName]?: ValueOf<(typeof EXTRA_KEYS)[K]> };

export const EXTRA_NAMES = Object.keys(EXTRA_KEYS) as ExtraName[];

/** One key's declaration, with its value type erased, for the code that walks them all. */
export const extraKey = (name: ExtraName): ExtraKey<unknown> => EXTRA_KEYS[name] as unknown as ExtraKey<unknown>;
