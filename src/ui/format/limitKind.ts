import type { MaskInfo } from '../../core/index';

/** What the subdivision converges to: a continuous φ (and curve), a discontinuous one, or nothing (φ is not bounded). */
export type LimitKind = 'continuous' | 'discontinuous' | 'unbounded';

/** The kind of limit the mask has, from maskInfo's smoothness test (−1: not continuous). */
export function limitKind(info: MaskInfo): LimitKind {
  return info.smoothness < 0 ? 'discontinuous' : 'continuous';
}

/** φ's support [first, last]: where the refinable function lives, from the mask's first and last non-zero coefficient. */
export function supportInterval(info: MaskInfo): readonly [number, number] {
  return [0, info.support];
}
