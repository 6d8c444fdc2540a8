import { schemesEqual } from '../design';
import type { Scheme } from '../types';
import type { OverlaySpec } from './lessons';

/*
 * A figure's reference series can be the live scheme itself (Fig. 6 opens at h = 0.75, one of its three series):
 * that series is the live curve, drawn once, in the live curve's ink, and named once in each legend.
 */

/** The reference series to draw beside the live one: every one but those that are the live scheme. */
export function distinctOverlays<T extends OverlaySpec>(series: readonly T[], live: Scheme): T[] {
  return series.filter((spec) => spec.pin !== undefined || !schemesEqual(spec.scheme, live));
}

/** The figure's or sweep's series that is the live scheme, whose label the live curve's legend entry takes; or null. */
export function liveOverlay<T extends OverlaySpec>(series: readonly T[], live: Scheme): T | null {
  return series.find((spec) => spec.pin === undefined && schemesEqual(spec.scheme, live)) ?? null;
}
