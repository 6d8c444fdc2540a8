import { MAX_SAMPLES } from '../../core/budgets';
import type { Point } from '../types';
import type { RawSubpath } from './curvePath';

/** One subpath of an imported SVG path, as the drawing shows it (y up), with dense samples of its curve. */
export interface ImportedSubpath {
  readonly closed: boolean;
  readonly curved: boolean;
  /** Its commands as written, e.g. "M C A Z". */
  readonly commands: string;
  readonly segments: number;
  /** The points where its segments end. */
  readonly nodes: readonly Point[];
  /** Points along it, x, y interleaved, spaced well under the error a fit reports (a closed one's start not repeated). */
  readonly samples: Float64Array;
  /** Which shape of a file it is in, when there are several. */
  readonly source?: string;
}

/** An SVG path brought in to fit a control polygon to: its subpaths, the one chosen, and where it came from. */
export interface ImportedPath {
  readonly subpaths: readonly ImportedSubpath[];
  readonly chosen: number;
  /** Where it came from, for the user ("the SVG file 'logo.svg', path 2"). */
  readonly from: string;
}

/** The y range the flip keeps: y becomes top + bottom − y, so the shape stays where it was in its frame. */
export type Frame = readonly [top: number, bottom: number];

// The most samples all subpaths together get (core/budgets): a fit measures its error against each of them.
export { MAX_SAMPLES };
/** Samples per the frame's diagonal: fine enough that a fit's error is measured well under what it reports. */
const SAMPLES_PER_DIAGONAL = 4000;
/** Every piece gets at least this many samples: a short curve still shows its bend. */
const MIN_SAMPLES_PER_PIECE = 4;

/** The y range of every node, for a path that has no frame of its own (a pasted one). */
export function nodeFrame(subpaths: readonly RawSubpath[]): Frame {
  let top = Infinity, bottom = -Infinity;
  for (const sub of subpaths) for (const [, y] of sub.nodes) [top, bottom] = [Math.min(top, y), Math.max(bottom, y)];
  return Number.isFinite(top) ? [top, bottom] : [0, 0];
}

function diagonal(subpaths: readonly RawSubpath[]): number {
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (const sub of subpaths) {
    for (const [x, y] of sub.nodes) [x0, y0, x1, y1] = [Math.min(x0, x), Math.min(y0, y), Math.max(x1, x), Math.max(y1, y)];
  }
  return Number.isFinite(x0) ? Math.hypot(x1 - x0, y1 - y0) : 0;
}

/** The subpaths flipped to y up within `frame` and sampled, at most MAX_SAMPLES points in all. */
export function importSubpaths(subpaths: readonly RawSubpath[], frame: Frame): readonly ImportedSubpath[] {
  const total = subpaths.reduce((sum, sub) => sum + sub.pieces.reduce((s, p) => s + p.length, 0), 0);
  const spacing = Math.max(diagonal(subpaths) / SAMPLES_PER_DIAGONAL, total / Math.max(1, MAX_SAMPLES - MIN_SAMPLES_PER_PIECE * countPieces(subpaths)), Number.MIN_VALUE);
  const flip = (y: number) => frame[0] + frame[1] - y + 0;
  return subpaths.map((sub) => {
    const out: number[] = [sub.start[0], sub.start[1]];
    for (const piece of sub.pieces) piece.sample(Math.max(MIN_SAMPLES_PER_PIECE, Math.ceil(piece.length / spacing)), out);
    // A closed subpath ends where it starts: that point is there once.
    if (sub.closed && out.length > 2) out.length -= 2;
    const samples = Float64Array.from(out);
    for (let i = 1; i < samples.length; i += 2) samples[i] = flip(samples[i]!);
    return {
      closed: sub.closed,
      curved: sub.curved,
      commands: sub.commands,
      segments: sub.segments,
      nodes: sub.nodes.map(([x, y]): Point => [x + 0, flip(y)]),
      samples,
      ...(sub.source === undefined ? {} : { source: sub.source }),
    };
  });
}

function countPieces(subpaths: readonly RawSubpath[]): number {
  return subpaths.reduce((sum, sub) => sum + sub.pieces.length, 0);
}
