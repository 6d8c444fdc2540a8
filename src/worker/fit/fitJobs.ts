import { fitControlPolygon, limitCurveDistance, type Ends } from '../../core/index';
import { POINT_GRID } from '../../core/budgets';
import { makeMask, type Scheme } from '../../schemes/index';

/** A fit of n control points to an imported subpath's samples under a scheme, as the design would take it. */
export interface FitPolygonInput {
  readonly samples: Float64Array;
  readonly n: number;
  readonly scheme: Scheme;
  readonly closed: boolean;
  readonly ends: Ends;
}

export interface FitPolygonOutput {
  /** The control points on the design's grid, interleaved [x0, y0, …]. */
  readonly points: Float64Array;
  readonly iterations: number;
  /** The two-sided distance between the samples and the limit curve of the points as kept (on the grid). */
  readonly maxError: number;
}

/** The current design's points measured against the samples (h swept on a fit). */
export interface CurveDistanceInput {
  readonly samples: Float64Array;
  readonly points: Float64Array;
  readonly scheme: Scheme;
  readonly closed: boolean;
  readonly ends: Ends;
}

const GRID_STEPS = Math.round(1 / POINT_GRID);

/** Least squares with parameter correction (core's fitControlPolygon), then the error of the points as kept. */
export function fitPolygonJob(input: FitPolygonInput): FitPolygonOutput {
  const mask = makeMask(input.scheme);
  const shape = { closed: input.closed, ends: input.ends };
  const fit = fitControlPolygon(input.samples, input.n, mask, shape);
  // The grid the design keeps its points on (state's roundPoint): the error is the one of the points it will hold.
  const points = fit.points.map((v) => Math.round(v * GRID_STEPS) / GRID_STEPS + 0);
  return { points, iterations: fit.iterations, maxError: limitCurveDistance(input.samples, points, mask, shape) };
}

export function curveDistanceJob(input: CurveDistanceInput): number {
  return limitCurveDistance(input.samples, input.points, makeMask(input.scheme), { closed: input.closed, ends: input.ends });
}

export const fitJobs = { fit: fitPolygonJob, distance: curveDistanceJob } as const;
export type FitJobs = typeof fitJobs;
export type FitJobKind = keyof FitJobs;

export interface FitRequest<K extends FitJobKind = FitJobKind> {
  readonly id: number;
  readonly kind: K;
  readonly input: Parameters<FitJobs[K]>[0];
}

export type FitResponse<K extends FitJobKind = FitJobKind> =
  | { readonly id: number; readonly ok: true; readonly output: ReturnType<FitJobs[K]> }
  | { readonly id: number; readonly ok: false; readonly error: string };

/** One request, its failure as its message: the same in the worker and on the page. */
export function runFitRequest<K extends FitJobKind>(request: FitRequest<K>): FitResponse<K> {
  try {
    const run = fitJobs[request.kind] as (input: FitRequest<K>['input']) => ReturnType<FitJobs[K]>;
    return { id: request.id, ok: true, output: run(request.input) };
  } catch (error) {
    return { id: request.id, ok: false, error: error instanceof Error ? error.message.replace(/\.$/, '') : String(error) };
  }
}
