import { MAX_COORDINATE, MAX_POINTS } from '../../budgets';
import type { Failure } from '../result';
import type { Point } from '../types';

/** The vertices of one straight-line SVG subpath, in the path's own coordinates (y down), and whether Z closes it. */
export type PathResult = { readonly ok: true; readonly points: readonly Point[]; readonly closed: boolean } | Failure;

type Token = { readonly kind: 'command'; readonly letter: string; readonly at: number } | { readonly kind: 'number'; readonly value: number; readonly at: number };

const NUMBER = /[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?/y;
const SEPARATOR = /[\s,]+/y;
const STRAIGHT = 'MLHVZ';
const CURVES = 'CSQTA';
const CURVE_NAMES: Readonly<Record<string, string>> = { C: 'cubic Bézier', S: 'smooth cubic Bézier', Q: 'quadratic Bézier', T: 'smooth quadratic Bézier', A: 'elliptical arc' };

const fail = (error: string): Failure => ({ ok: false, error });

function tokens(d: string): Token[] | Failure {
  const out: Token[] = [];
  let at = 0;
  while (at < d.length) {
    SEPARATOR.lastIndex = at;
    if (SEPARATOR.exec(d) !== null) {
      at = SEPARATOR.lastIndex;
      continue;
    }
    const char = d[at]!;
    if (/[a-z]/i.test(char)) {
      const upper = char.toUpperCase();
      if (CURVES.includes(upper)) {
        return fail(`the path has a curve (${char}, ${CURVE_NAMES[upper]}, at character ${at + 1}); only straight segments (M, L, H, V and Z) make a polygon`);
      }
      if (!STRAIGHT.includes(upper)) return fail(`'${char}' at character ${at + 1} is not an SVG path command`);
      out.push({ kind: 'command', letter: char, at });
      at += 1;
      continue;
    }
    NUMBER.lastIndex = at;
    const match = NUMBER.exec(d);
    if (match === null) return fail(`unexpected '${char}' at character ${at + 1}`);
    out.push({ kind: 'number', value: Number(match[0]), at });
    at = NUMBER.lastIndex;
  }
  return out;
}

/**
 * The polygon an SVG path's `d` draws with M, L, H, V and Z, absolute or relative (with the implicit
 * lineto after a moveto). Curves, a second subpath and malformed numbers are refused with a message that
 * says what and where (characters counted from 1).
 */
export function parseSvgPath(d: string): PathResult {
  const list = tokens(d);
  if (!Array.isArray(list)) return list;
  if (list.length === 0) return fail('the path is empty: give a d string such as M 0 0 L 1 0 L 1 1 Z');
  const first = list[0]!;
  if (first.kind !== 'command' || first.letter.toUpperCase() !== 'M') return fail('a path must start with M (move to)');
  const points: Point[] = [];
  let x = 0, y = 0;
  let closed = false;
  let i = 0;
  const numbers = (command: Extract<Token, { kind: 'command' }>, per: number): number[][] | Failure => {
    const groups: number[][] = [];
    while (i < list.length && list[i]!.kind === 'number') {
      const group: number[] = [];
      for (let k = 0; k < per; k++) {
        const token = list[i];
        if (token === undefined || token.kind !== 'number') return fail(`${command.letter} at character ${command.at + 1} needs ${per === 2 ? 'pairs of numbers' : 'numbers'}`);
        group.push(token.value);
        i++;
      }
      groups.push(group);
    }
    if (groups.length === 0 && per > 0) return fail(`${command.letter} at character ${command.at + 1} has no coordinates`);
    return groups;
  };
  while (i < list.length) {
    const command = list[i]!;
    if (command.kind !== 'command') return fail(`a number at character ${command.at + 1} follows no command`);
    i++;
    const letter = command.letter.toUpperCase();
    const relative = command.letter !== letter;
    if (closed || (letter === 'M' && points.length > 0)) {
      return fail(`the path has more than one subpath (${command.letter} at character ${command.at + 1}); import one polygon at a time`);
    }
    if (letter === 'Z') {
      closed = true;
      continue;
    }
    const groups = numbers(command, letter === 'H' || letter === 'V' ? 1 : 2);
    if (!Array.isArray(groups)) return groups;
    for (const group of groups) {
      const [a, b] = group as [number, number?];
      if (letter === 'H') x = relative ? x + a : a;
      else if (letter === 'V') y = relative ? y + a : a;
      else {
        x = relative ? x + a : a;
        y = relative ? y + b! : b!;
      }
      if (!Number.isFinite(x) || !Number.isFinite(y)) return fail(`a coordinate near character ${command.at + 1} is not finite`);
      if (points.length === MAX_POINTS) return fail(`the path has more than ${MAX_POINTS} points, the most a design can have`);
      points.push([x, y]);
    }
  }
  // "L x0 y0 Z" draws the closing edge twice; the repeated start is not a new vertex.
  const last = points[points.length - 1]!;
  if (closed && points.length > 1 && last[0] === points[0]![0] && last[1] === points[0]![1]) points.pop();
  return { ok: true, points, closed };
}

/** An affine map [a, b, c, d, e, f]: (x, y) → (a·x + c·y + e, b·x + d·y + f), as SVG writes matrix(). */
export type Affine = readonly [number, number, number, number, number, number];
export const IDENTITY: Affine = [1, 0, 0, 1, 0, 0];

/**
 * The design's points for SVG coordinates: mapped by `toRoot` (the transforms above the path) and then
 * flipped, because SVG's y axis points down and the editor's up, so the polygon looks as the SVG draws it.
 */
export function polygonFromSvg(points: readonly Point[], toRoot: Affine = IDENTITY): { readonly ok: true; readonly points: readonly Point[] } | Failure {
  const [a, b, c, d, e, f] = toRoot;
  const out: Point[] = [];
  for (const [x, y] of points) {
    const u = a * x + c * y + e;
    const v = -(b * x + d * y + f);
    if (!(Math.abs(u) <= MAX_COORDINATE && Math.abs(v) <= MAX_COORDINATE)) {
      return fail(`a vertex lies at (${u}, ${v}); coordinates must be at most 1e6 in size`);
    }
    out.push([u + 0, v + 0]);
  }
  return { ok: true, points: out };
}
