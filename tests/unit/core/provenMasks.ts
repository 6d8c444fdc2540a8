import type { Mask } from '../../../src/core/index';
import { gppScheme, makeMask, pitolliScheme } from '../../../src/schemes/index';

// Core's masks carry no family; the registry attaches the paper's total-positivity verdict that open curves through
// their end points require, as the app does.
export const pitolliMask = (h: number, N: number, M: number): Mask => makeMask(pitolliScheme(h, N, M));
export const gppMask = (m: number, h: number, l?: number): Mask => makeMask(gppScheme(m, h, l));
