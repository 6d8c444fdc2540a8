import svgpath from 'svgpath';

/**
 * Readers of the exported curve files, written apart from the writers: svgpath for the SVG path, a group-code
 * reader for DXF and a regex for TikZ. Each gives the file's curve as dense points in the file's own coordinates.
 */
export type XY = readonly [number, number];

const SAMPLES = 160;

function cubicPoints(p0: XY, p1: XY, p2: XY, p3: XY, out: XY[]): void {
  for (let j = 1; j <= SAMPLES; j++) {
    const u = j / SAMPLES, v = 1 - u;
    const w = [v * v * v, 3 * v * v * u, 3 * v * u * u, u * u * u] as const;
    out.push([w[0] * p0[0] + w[1] * p1[0] + w[2] * p2[0] + w[3] * p3[0], w[0] * p0[1] + w[1] * p1[1] + w[2] * p2[1] + w[3] * p3[1]]);
  }
}

/** An SVG path's points (cubics sampled, lines as their ends) and its counts of C commands and subpaths. */
export function svgPathPoints(d: string): { points: XY[]; cubics: number; subpaths: number; closed: boolean } {
  const points: XY[] = [];
  let cubics = 0, subpaths = 0, closed = false;
  let start: XY = [0, 0];
  svgpath(d).abs().unshort().iterate((segment, _index, x, y) => {
    const [command, ...v] = segment as [string, ...number[]];
    if (command === 'M') {
      subpaths++;
      start = [v[0]!, v[1]!];
      points.push(start);
    } else if (command === 'C') {
      cubics++;
      cubicPoints([x, y], [v[0]!, v[1]!], [v[2]!, v[3]!], [v[4]!, v[5]!], points);
    } else if (command === 'L') {
      points.push([v[0]!, v[1]!]);
    } else if (command === 'Z') {
      closed = true;
      points.push(start);
    } else {
      throw new Error(`unexpected path command ${command}`);
    }
  });
  return { points, cubics, subpaths, closed };
}

export interface DxfEntity {
  readonly type: string;
  readonly groups: readonly (readonly [number, string])[];
}

/** A DXF file's header variables (first value of each) and its entities, each with its group codes in order. */
export function readDxf(text: string): { header: Map<string, string>; entities: DxfEntity[] } {
  const lines = text.split(/\r?\n/);
  const pairs: [number, string][] = [];
  for (let i = 0; i + 1 < lines.length; i += 2) pairs.push([Number(lines[i]!.trim()), lines[i + 1]!.trim()]);
  const header = new Map<string, string>();
  const entities: DxfEntity[] = [];
  let section = '';
  let current: { type: string; groups: [number, string][] } | null = null;
  for (let i = 0; i < pairs.length; i++) {
    const [code, value] = pairs[i]!;
    if (code === 0 && value === 'SECTION') {
      section = pairs[i + 1]![1];
      i++;
      continue;
    }
    if (section === 'HEADER' && code === 9) header.set(value, pairs[i + 1]![1]);
    if (section === 'ENTITIES') {
      if (code === 0) {
        current = value === 'ENDSEC' ? null : { type: value, groups: [] };
        if (current !== null) entities.push(current);
      } else current?.groups.push([code, value]);
    }
  }
  return { header, entities };
}

const values = (entity: DxfEntity, code: number): number[] => entity.groups.filter(([c]) => c === code).map(([, v]) => Number(v));
const first = (entity: DxfEntity, code: number): number => values(entity, code)[0]!;
export const dxfLayer = (entity: DxfEntity): string => entity.groups.find(([c]) => c === 8)![1];

/** A DXF SPLINE's points over its domain knots[degree] … knots[count] (de Boor at each of `perSpan` steps of each span). */
export function splinePoints(entity: DxfEntity, perSpan = SAMPLES): { points: XY[]; degree: number; knots: number[]; controls: XY[] } {
  const degree = first(entity, 71);
  const knots = values(entity, 40);
  const xs = values(entity, 10), ys = values(entity, 20);
  const controls = xs.map((x, k): XY => [x, ys[k]!]);
  if (knots.length !== first(entity, 72) || controls.length !== first(entity, 73)) throw new Error('SPLINE counts disagree with its data');
  if (knots.length !== controls.length + degree + 1) throw new Error('SPLINE knots are not controls + degree + 1');
  const points: XY[] = [];
  for (let mu = degree; mu < controls.length; mu++) {
    const a = knots[mu]!, b = knots[mu + 1]!;
    if (!(b > a)) continue;
    for (let j = points.length === 0 ? 0 : 1; j <= perSpan; j++) {
      const t = a + ((b - a) * j) / perSpan;
      const d = controls.slice(mu - degree, mu + 1).map((p) => [p[0], p[1]]);
      for (let r = 1; r <= degree; r++) {
        for (let i = degree; i >= r; i--) {
          const k = mu - degree + i;
          const alpha = (t - knots[k]!) / (knots[k + degree + 1 - r]! - knots[k]!);
          d[i] = [(1 - alpha) * d[i - 1]![0]! + alpha * d[i]![0]!, (1 - alpha) * d[i - 1]![1]! + alpha * d[i]![1]!];
        }
      }
      points.push([d[degree]![0]!, d[degree]![1]!]);
    }
  }
  return { points, degree, knots, controls };
}

export function lwpolylineVertices(entity: DxfEntity): { vertices: XY[]; closed: boolean } {
  const xs = values(entity, 10), ys = values(entity, 20);
  if (xs.length !== first(entity, 90)) throw new Error('LWPOLYLINE count disagrees with its vertices');
  return { vertices: xs.map((x, k): XY => [x, ys[k]!]), closed: (first(entity, 70) & 1) === 1 };
}

const PAIR = /\((-?[\d.]+(?:e-?\d+)?),(-?[\d.]+(?:e-?\d+)?)\)/g;
const pair = (text: string): XY[] => [...text.matchAll(PAIR)].map((m): XY => [Number(m[1]), Number(m[2])]);

/** The TikZ code's curve (the \draw with `.. controls`), sampled, and its dashed polygon's vertices. */
export function tikzCurve(code: string): { points: XY[]; cubics: number; closed: boolean; polygon: XY[] } {
  const draw = /\\draw\[line width[^\]]*\]\s*(\([^)]*\))([\s\S]*?);/.exec(code);
  if (draw === null) throw new Error('no curve \\draw in the TikZ code');
  let at = pair(draw[1]!)[0]!;
  const start = at;
  const points: XY[] = [at];
  let cubics = 0, closed = false;
  for (const m of draw[2]!.matchAll(/\.\.\s*controls\s*(\([^)]*\))\s*and\s*(\([^)]*\))\s*\.\.\s*(\([^)]*\)|cycle)/g)) {
    const c1 = pair(m[1]!)[0]!, c2 = pair(m[2]!)[0]!;
    const end = m[3] === 'cycle' ? start : pair(m[3]!)[0]!;
    if (m[3] === 'cycle') closed = true;
    cubicPoints(at, c1, c2, end, points);
    cubics++;
    at = end;
  }
  const dashed = /\\draw\[gray, dashed\]([^;]*);/.exec(code);
  return { points, cubics, closed, polygon: dashed === null ? [] : pair(dashed[1]!) };
}

function segmentDistance(x: number, y: number, a: XY, b: XY): number {
  const ex = b[0] - a[0], ey = b[1] - a[1], l2 = ex * ex + ey * ey;
  const s = l2 > 0 ? Math.min(1, Math.max(0, ((x - a[0]) * ex + (y - a[1]) * ey) / l2)) : 0;
  return Math.hypot(a[0] + s * ex - x, a[1] + s * ey - y);
}

/**
 * The farthest of `from` from the polyline `to`, exact where it is at most `cap`; a point farther than `cap`
 * from every segment counts as Infinity. The segments sit in a grid of cap-sized cells, so each point looks at few.
 */
export function oneSided(from: readonly XY[], to: readonly XY[], cap: number): number {
  const cells = new Map<string, number[]>();
  const key = (i: number, j: number): string => `${i},${j}`;
  for (let k = 0; k + 1 < to.length; k++) {
    const [a, b] = [to[k]!, to[k + 1]!];
    const i0 = Math.floor((Math.min(a[0], b[0]) - cap) / cap), i1 = Math.floor((Math.max(a[0], b[0]) + cap) / cap);
    const j0 = Math.floor((Math.min(a[1], b[1]) - cap) / cap), j1 = Math.floor((Math.max(a[1], b[1]) + cap) / cap);
    for (let i = i0; i <= i1; i++) for (let j = j0; j <= j1; j++) {
      const list = cells.get(key(i, j));
      if (list === undefined) cells.set(key(i, j), [k]);
      else list.push(k);
    }
  }
  let worst = 0;
  for (const [x, y] of from) {
    let best = Infinity;
    for (const k of cells.get(key(Math.floor(x / cap), Math.floor(y / cap))) ?? []) best = Math.min(best, segmentDistance(x, y, to[k]!, to[k + 1]!));
    if (best > cap) best = Infinity;
    worst = Math.max(worst, best);
  }
  return worst;
}

/** The two-sided distance between two polylines, where it is at most `cap` (else Infinity). */
export const twoSided = (a: readonly XY[], b: readonly XY[], cap: number): number => Math.max(oneSided(a, b, cap), oneSided(b, a, cap));

/**
 * The map from file coordinates to design coordinates found from the file's own control points: a scale, an
 * offset and (SVG) a flip of y, by least squares over all the points.
 */
export function designMap(file: readonly XY[], design: readonly XY[], flipY: boolean): (p: XY) => XY {
  const n = design.length;
  const mean = (ps: readonly XY[], k: 0 | 1): number => ps.reduce((s, p) => s + p[k], 0) / n;
  const fx = mean(file, 0), fy = mean(file, 1), dx = mean(design, 0), dy = mean(design, 1);
  const sign = flipY ? -1 : 1;
  let num = 0, den = 0;
  for (let k = 0; k < n; k++) {
    num += (design[k]![0] - dx) * (file[k]![0] - fx) + sign * (design[k]![1] - dy) * (file[k]![1] - fy);
    den += (file[k]![0] - fx) ** 2 + (file[k]![1] - fy) ** 2;
  }
  const scale = num / den;
  return ([x, y]) => [dx + scale * (x - fx), dy + sign * scale * (y - fy)];
}
