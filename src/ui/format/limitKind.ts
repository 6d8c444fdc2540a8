import type { MaskInfo } from '../../core/index';

/**
 * What the subdivision converges to, as maskInfo's regularity test found: a continuous φ (and curve), one with
 * jumps, nothing (φ is not bounded), or undecided ('unknown': continuity not shown either way).
 */
export type LimitKind = 'continuous' | 'discontinuous' | 'unbounded' | 'unknown';

/** The fields of maskInfo these views read, in the shape of the regularity test (support as [first, last]). */
type Regularity = { readonly continuity?: LimitKind; readonly support: number | readonly [number, number]; readonly smoothness: number };

/** The kind of limit the mask has: maskInfo's continuity where it gives one, else from its smoothness (−1: not continuous). */
export function limitKind(info: MaskInfo): LimitKind {
  const { continuity, smoothness } = info as unknown as Regularity;
  return continuity ?? (smoothness < 0 ? 'discontinuous' : 'continuous');
}

/** φ's support [first, last], from the mask's first and last non-zero coefficient (maskInfo's support). */
export function supportInterval(info: MaskInfo): readonly [number, number] {
  const { support } = info as unknown as Regularity;
  return typeof support === 'number' ? [0, support] : support;
}

/** Whether the limit is drawn as its exact points, unjoined: it is shown to jump, or to grow without bound. */
export function drawnUnjoined(info: MaskInfo): boolean {
  const kind = limitKind(info);
  return kind === 'discontinuous' || kind === 'unbounded';
}
