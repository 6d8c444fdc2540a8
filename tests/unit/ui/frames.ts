import { limitPoints, maskInfo, refinableValues } from '../../../src/core/index';
import { makeMask } from '../../../src/schemes/index';
import type { Design } from '../../../src/state/types';
import type { FrameResult } from '../../../src/worker/protocol';

/** A worker frame as computeFrame gives it: the exact limit points at `level` and φ at `phiLevel`. */
export function frameOf(design: Design, id = 1, level = 3, phiLevel = 5): FrameResult {
  const mask = makeMask(design.scheme);
  return {
    type: 'frame',
    id,
    scheme: design.scheme,
    mask: mask.coefficients.slice(),
    dilation: mask.dilation,
    curve: limitPoints(Float64Array.from(design.points.flat()), mask, level, { closed: design.closed }),
    phi: refinableValues(mask, phiLevel),
    phiLevel,
    levels: [],
    info: maskInfo(mask),
    level,
    computeMs: 1,
    schemeMs: 0,
  };
}
