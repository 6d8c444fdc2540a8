import { type Scheme } from '../schemes/index';
import { curveLayout, curvePoints, levelsValueCount, subdivideLevels, type Ends, type Mask, type Samples } from '../core/index';
import { createBufferPool, type BufferPool } from './bufferPool';
import { checkBudget, checkLevel } from './requestGuard';
import { endsFallbackMessage } from './endsFallback';
import type { NamedMessage } from '../i18n/catalog';

/** A limit curve with what is drawn beside it, for one scheme: a frame of the app and an item of a sweep alike. */
export interface CurveFrame {
  readonly scheme: Scheme;
  readonly mask: Float64Array;
  readonly dilation: number;
  /** Exact curve points at the parameters of curveLayout(n, mask, level, closed, ends), interleaved. */
  readonly curve: Float64Array;
  readonly phi: Samples;
  /** The φ samples' level: spacing M^−phiLevel. */
  readonly phiLevel: number;
  /** Level-1 … level-k control polygons, interleaved. */
  readonly levels: readonly Float64Array[];
  /** The level computed: the one asked for (the planner, not the worker, lowers levels). */
  readonly level: number;
  /** Something the user should know about this curve, e.g. that end-point interpolation fell back to free ends. */
  readonly warning?: string;
  /** Set when interpolated ends were asked for and could not be had: why. The curve then has free ends. */
  readonly endsFallback?: string;
  /** The same reason, as a message said in the page's language by the main thread. */
  readonly endsFallbackMessage?: NamedMessage;
  /** The warning as a message, said in the page's language by the main thread (warning is its English). */
  readonly warningMessage?: NamedMessage;
}

/** What a curve is asked for: the polygon, its kind, and the levels wanted. */
export interface CurveRequest {
  readonly points: Float64Array;
  readonly closed: boolean;
  readonly ends: Ends;
  readonly level: number;
  /** Level-1 … `levels` control polygons to return too (0: none). */
  readonly levels: number;
}

/** What a curve frame takes from its scheme: the mask and its φ samples at the level wanted. */
export interface SchemeSamples {
  readonly scheme: Scheme;
  readonly mask: Mask;
  readonly phi: Samples;
  readonly phiLevel: number;
}

/**
 * The curve frame of `request` for one scheme, at exactly the levels asked: a request over the hard budget
 * (requestGuard) or any other bad input throws a RangeError. The curve, the polygons and the scratch come from `pool` where it has them.
 */
export function computeCurveFrame(request: CurveRequest, scheme: SchemeSamples, pool: BufferPool = createBufferPool(0)): CurveFrame {
  const { mask, phi } = scheme;
  const { points, closed, ends } = request;
  // The core's own check of the points, before any subdivision, so that a refusal names the caller's
  // points (and the budget check below meets only valid counts); level 0 costs O(n).
  curvePoints(points, mask, 0, { closed });
  const n = points.length / 2;
  const { level } = request;
  checkLevel(level, 'level');
  checkBudget(curveLayout(n, mask, level, closed, ends).values, `level ${level}`);
  checkLevel(request.levels, 'levels');
  checkBudget(levelsValueCount(n, mask, request.levels, closed), `levels = ${request.levels}`);
  const { curve, levels, endsFallback } = curveWithFallback({ ...request, mask }, pool);
  return {
    scheme: scheme.scheme,
    mask: mask.coefficients.slice(),
    dilation: mask.dilation,
    curve,
    // Copies into reused memory: the frame's buffers are transferred, and the scheme's own stay cached.
    phi: { x: copyInto(pool.take(phi.x.length), phi.x), y: copyInto(pool.take(phi.y.length), phi.y) },
    phiLevel: scheme.phiLevel,
    levels,
    level,
    ...(endsFallback === undefined ? {} : fallbackFields(endsFallback)),
  };
}

/** The fallback's reason and its warning, in English and as messages. */
function fallbackFields(endsFallback: string): Pick<CurveFrame, 'endsFallback' | 'endsFallbackMessage' | 'warning' | 'warningMessage'> {
  const why = endsFallbackMessage(endsFallback);
  return {
    endsFallback,
    endsFallbackMessage: why,
    warning: `Interpolated ends are not available here (${endsFallback}); drawing free ends.`,
    warningMessage: { key: 'errors.ends.fallback', params: { why } },
  };
}

function copyInto(target: Float64Array, source: Float64Array): Float64Array {
  target.set(source);
  return target;
}

interface Drawn {
  readonly curve: Float64Array;
  readonly levels: Float64Array[];
  readonly endsFallback?: string;
}

/** A curve request with its mask. */
interface MaskedRequest extends CurveRequest {
  readonly mask: Mask;
}

/**
 * End-point interpolation needs a blending B-basis, which some masks do not give (a_0 = 0, as at h = 0, or
 * no total positivity): then the free-ends curve is drawn and the reason is passed on, so the canvas is never blank.
 */
function curveWithFallback(request: MaskedRequest, pool: BufferPool): Drawn {
  try {
    return drawn(request, pool);
  } catch (error) {
    if (!(error instanceof RangeError) || request.closed || request.ends !== 'interpolate') throw error;
    const free = drawn({ ...request, ends: 'free' }, pool);
    return { ...free, endsFallback: error.message.trim().replace(/\.+$/, '') };
  }
}

function drawn({ points, mask, level, levels, closed, ends }: MaskedRequest, pool: BufferPool): Drawn {
  const n = points.length / 2;
  const layout = curveLayout(n, mask, level, closed, ends);
  const scratch = pool.take(layout.scratch);
  try {
    const curve = curvePoints(points, mask, level, { closed, ends, out: pool.take(2 * layout.count), scratch });
    const out = Array.from({ length: levels }, (_, k) => pool.take(2 * curveLayout(n, mask, k + 1, closed).polygonPoints));
    return { curve, levels: subdivideLevels(points, mask, levels, { closed, ends, out }) };
  } finally {
    pool.give(scratch.buffer as ArrayBuffer);
  }
}
