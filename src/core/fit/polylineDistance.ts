/** Segments per chunk of the bounding-box pruning: a few dozen keeps both the chunk scan and each chunk short. */
const CHUNK = 32;

/** The squared distance from (px, py) to the segment a–b. */
function segmentDistance2(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const length2 = dx * dx + dy * dy;
  let t = length2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / length2 : 0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  const ex = ax + t * dx - px;
  const ey = ay + t * dy - py;
  return ex * ex + ey * ey;
}

/** A polyline's segments in chunks, each with its bounding box, for distance queries that skip far chunks. */
interface Chunked {
  readonly points: Float64Array;
  readonly segments: number;
  readonly closed: boolean;
  /** [minX, minY, maxX, maxY] per chunk. */
  readonly boxes: Float64Array;
}

function chunked(points: Float64Array, closed: boolean): Chunked {
  const count = points.length / 2;
  const segments = count < 2 ? 0 : closed ? count : count - 1;
  const chunks = Math.ceil(segments / CHUNK);
  const boxes = new Float64Array(4 * chunks);
  for (let c = 0; c < chunks; c++) {
    let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
    const end = Math.min(segments, (c + 1) * CHUNK);
    for (let s = c * CHUNK; s <= end; s++) {
      const i = 2 * (s % count);
      minX = Math.min(minX, points[i]!);
      maxX = Math.max(maxX, points[i]!);
      minY = Math.min(minY, points[i + 1]!);
      maxY = Math.max(maxY, points[i + 1]!);
    }
    boxes.set([minX, minY, maxX, maxY], 4 * c);
  }
  return { points, segments, closed, boxes };
}

/** The squared distance from (px, py) to the segments of chunk c. */
function chunkDistance2(line: Chunked, c: number, px: number, py: number, best: number): number {
  const { points, segments } = line;
  const count = points.length / 2;
  const end = Math.min(segments, (c + 1) * CHUNK);
  for (let s = c * CHUNK; s < end; s++) {
    const a = 2 * s;
    const b = 2 * ((s + 1) % count);
    const d2 = segmentDistance2(px, py, points[a]!, points[a + 1]!, points[b]!, points[b + 1]!);
    if (d2 < best) best = d2;
  }
  return best;
}

/**
 * The distance from (px, py) to the nearest point of the polyline, and the chunk it is in: exact, since every
 * chunk whose box could hold a nearer point is searched. Starting from `hint` (the last query's chunk, for
 * points that follow a curve) makes the first distance small, and most boxes are then passed over.
 */
function distanceTo(line: Chunked, px: number, py: number, hint: number): { readonly distance: number; readonly chunk: number } {
  const { points, segments, boxes } = line;
  const count = points.length / 2;
  if (segments === 0) return { distance: count === 0 ? Infinity : Math.hypot(points[0]! - px, points[1]! - py), chunk: 0 };
  const chunks = boxes.length / 4;
  const first = hint >= 0 && hint < chunks ? hint : 0;
  let best = chunkDistance2(line, first, px, py, Infinity);
  let chunk = first;
  for (let c = 0; c < chunks; c++) {
    if (c === first) continue;
    const ox = Math.max(boxes[4 * c]! - px, 0, px - boxes[4 * c + 2]!);
    const oy = Math.max(boxes[4 * c + 1]! - py, 0, py - boxes[4 * c + 3]!);
    if (ox * ox + oy * oy >= best) continue;
    const d2 = chunkDistance2(line, c, px, py, best);
    if (d2 < best) [best, chunk] = [d2, c];
  }
  return { distance: Math.sqrt(best), chunk };
}

/** The largest distance from a vertex of `from` to the polyline `to`. */
export function oneSidedDistance(from: Float64Array, to: Float64Array, toClosed: boolean): number {
  const line = chunked(to, toClosed);
  let worst = 0;
  let hint = 0;
  for (let i = 0; i + 1 < from.length; i += 2) {
    const { distance, chunk } = distanceTo(line, from[i]!, from[i + 1]!, hint);
    worst = Math.max(worst, distance);
    hint = chunk;
  }
  return worst;
}

/**
 * The two-sided (Hausdorff) distance between two polylines, as the largest distance from a vertex of either to
 * the other polyline. Both should be sampled densely (vertices spaced well under the distance that matters): the
 * points between two vertices are not measured, so it can miss by at most half the longest segment.
 */
export function polylineDistance(a: Float64Array, aClosed: boolean, b: Float64Array, bClosed: boolean): number {
  return Math.max(oneSidedDistance(a, b, bClosed), oneSidedDistance(b, a, aClosed));
}
