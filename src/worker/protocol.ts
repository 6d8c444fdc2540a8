import type { MaskInfo, MaskSource } from '../core/types';

/** Main thread → worker: compute one frame. The newest id wins. */
export interface FrameRequest {
  readonly type: 'frame';
  readonly id: number;
  readonly scheme: MaskSource;
  /** Control points [x0, y0, …]; the buffer is transferred. */
  readonly points: Float64Array;
  readonly closed: boolean;
  readonly ends: 'free' | 'interpolate';
  /** Subdivision level of the limit curve, already resolved from 'auto'. */
  readonly level: number;
  /** Level of the φ samples. */
  readonly phiLevel: number;
  /** Send the level-1 … levels control polygons too (0: none). */
  readonly levels: number;
}

/** Main thread → worker: forget a request that has not started. */
export interface CancelRequest {
  readonly type: 'cancel';
  readonly id: number;
}

/**
 * Main thread → worker, a test hook: the worker throws asynchronously (an uncaught error),
 * so that tests can check that the client restarts it. The app never sends it by itself.
 */
export interface CrashRequest {
  readonly type: 'crash';
}

/**
 * Main thread → worker: buffers of results it has drawn and no longer reads (transferred), for the
 * worker to compute later frames into instead of allocating.
 */
export interface RecycleRequest {
  readonly type: 'recycle';
  readonly buffers: readonly ArrayBuffer[];
}

export type WorkerRequest = FrameRequest | CancelRequest | CrashRequest | RecycleRequest;

/** Worker → main thread: every buffer is transferred, not copied. */
export interface FrameResult {
  readonly type: 'frame';
  readonly id: number;
  readonly mask: Float64Array;
  readonly dilation: number;
  /** Exact limit-curve points, interleaved. */
  readonly curve: Float64Array;
  readonly phi: { readonly x: Float64Array; readonly y: Float64Array };
  /** Level-1 … level-k control polygons, interleaved. */
  readonly levels: readonly Float64Array[];
  readonly info: MaskInfo;
  /** The level actually used: lower than asked when the cap on work was hit. */
  readonly level: number;
  readonly capped: boolean;
  readonly computeMs: number;
  /** Something the user should know about this frame, e.g. that end-point interpolation fell back to free ends. */
  readonly warning?: string;
  /** Set when interpolated ends were asked for and could not be had: why. The curve then has free ends. */
  readonly endsFallback?: string;
}

export interface ErrorResult {
  readonly type: 'error';
  readonly id: number;
  /** A specific message: which parameter, and the allowed range. */
  readonly message: string;
}

export type WorkerResponse = FrameResult | ErrorResult;
