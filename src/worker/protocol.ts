import { type Scheme } from '../schemes/index';
import type { MaskInfo } from '../core/index';
import type { CurveFrame, CurveRequest } from './curveFrame';

/**
 * Main thread → worker: compute one frame. The newest id wins. The control points' buffer is transferred;
 * the level is already resolved from 'auto'.
 */
export interface FrameRequest extends CurveRequest {
  readonly type: 'frame';
  readonly id: number;
  readonly scheme: Scheme;
  /** Level of the φ samples. */
  readonly phiLevel: number;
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

/** Worker → main thread: the curve frame of a request; every buffer is transferred, not copied. */
export interface FrameResult extends CurveFrame {
  readonly type: 'frame';
  readonly id: number;
  readonly info: MaskInfo;
  readonly computeMs: number;
  /** The part of computeMs spent on the scheme's mask, properties and φ: 0 when they were cached. */
  readonly schemeMs: number;
}

export interface ErrorResult {
  readonly type: 'error';
  readonly id: number;
  /** A specific message: which parameter, and the allowed range. */
  readonly error: string;
}

export type WorkerResponse = FrameResult | ErrorResult;
