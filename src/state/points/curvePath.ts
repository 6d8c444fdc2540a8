import svgpath from 'svgpath';
import { MAX_PATH_CHARS, MAX_SEGMENTS } from '../../core/budgets';
import { t } from '../../i18n/catalog';
import type { Failure } from '../result';
import type { Point } from '../types';
import type { Affine } from './svgPath';
import { arcSampler, cubicSampler, lineSampler, quadraticSampler, type Sampler } from './pathSampling';

/** One subpath of an SVG path, in the root's coordinates (y down), sampled densely along its curves and lines. */
export interface RawSubpath {
  readonly closed: boolean;
  /** The commands it uses, as written (upper case), e.g. "M C A Z". */
  readonly commands: string;
  /** Whether it has a curve or an arc (C, S, Q, T, A). */
  readonly curved: boolean;
  /** The points where its segments end (its start first; a closed one's repeated start left out). */
  readonly nodes: readonly Point[];
  readonly segments: number;
  /** Its pieces, each with a bound on its length and a sampler. */
  readonly pieces: readonly { readonly length: number; readonly sample: Sampler }[];
  readonly start: Point;
  /** Which shape of a file it is in ("path 2"), when there are several. */
  readonly source?: string;
}

// The most segments a path may have, and the longest d read (core/budgets): beyond them the work would freeze the tab.
export { MAX_PATH_CHARS, MAX_SEGMENTS };

const CURVED = /[CSQTA]/;

/**
 * The subpaths of an SVG path's d, through svgpath (its parser, transforms, absolute coordinates and smooth
 * curves written out): every command of SVG paths, relative or absolute, with the transform `toRoot` applied.
 */
export function readSubpaths(d: string, toRoot: Affine): { readonly ok: true; readonly subpaths: readonly RawSubpath[] } | Failure {
  if (d.length > MAX_PATH_CHARS) return { ok: false, error: t('curvesIn.tooLong', { length: String(d.length), max: String(MAX_PATH_CHARS) }) };
  if (d.trim() === '') return { ok: false, error: t('curvesIn.empty') };
  const raw = svgpath(d);
  const err = (raw as unknown as { err?: string }).err;
  // svgpath counts characters from 0; our messages, like an editor, from 1.
  if (err) {
    const at = /\(at pos (\d+)\)/.exec(err);
    const reason = err.replace(/^SvgPath: /, '').replace(/\s*\(at pos \d+\)/, '');
    return { ok: false, error: at === null ? t('curvesIn.unreadable', { reason }) : t('curvesIn.unreadableAt', { reason, at: String(Number(at[1]) + 1) }) };
  }
  const letters: string[] = [];
  raw.iterate((segment) => void letters.push(segment[0]));
  if (letters.length > MAX_SEGMENTS) return { ok: false, error: t('curvesIn.tooManySegments', { count: String(letters.length), max: String(MAX_SEGMENTS) }) };
  if (letters.length === 0 || letters[0]!.toUpperCase() !== 'M') return { ok: false, error: t('curvesIn.noMoveto') };
  const path = svgpath.from(d).matrix([...toRoot]).abs().unshort();
  const subpaths: RawSubpath[] = [];
  let current: { closed: boolean; commands: Set<string>; nodes: Point[]; pieces: { length: number; sample: Sampler }[]; start: Point } | null = null;
  const finish = () => {
    if (current === null) return;
    const { nodes, closed } = current;
    const last = nodes[nodes.length - 1]!;
    if (closed && nodes.length > 1 && last[0] === nodes[0]![0] && last[1] === nodes[0]![1]) nodes.pop();
    const commands = [...current.commands].join(' ');
    subpaths.push({ ...current, commands, curved: CURVED.test(commands), segments: current.pieces.length });
    current = null;
  };
  let bad: string | null = null;
  path.iterate((segment, index, x, y) => {
    const letter = letters[index]!.toUpperCase();
    const [kind, ...args] = segment as [string, ...number[]];
    if (bad !== null) return;
    if (args.some((v) => !Number.isFinite(v))) bad = t('curvesIn.notFinite', { index: String(index + 1), letter: letters[index]! });
    if (kind === 'M') {
      finish();
      current = { closed: false, commands: new Set(['M']), nodes: [[args[0]!, args[1]!]], pieces: [], start: [args[0]!, args[1]!] };
      return;
    }
    // A command after Z starts a new subpath at the last one's start.
    if (current === null || current.closed) {
      const start: Point = current?.start ?? [x, y];
      finish();
      current = { closed: false, commands: new Set(['M']), nodes: [start], pieces: [], start };
    }
    current.commands.add(letter);
    let end: Point;
    let piece: { length: number; sample: Sampler };
    switch (kind) {
      case 'Z':
        current.closed = true;
        end = current.start;
        piece = { length: Math.hypot(end[0] - x, end[1] - y), sample: lineSampler(x, y, end[0], end[1]) };
        break;
      case 'H':
        end = [args[0]!, y];
        piece = { length: Math.abs(args[0]! - x), sample: lineSampler(x, y, end[0], end[1]) };
        break;
      case 'V':
        end = [x, args[0]!];
        piece = { length: Math.abs(args[0]! - y), sample: lineSampler(x, y, end[0], end[1]) };
        break;
      case 'L':
        end = [args[0]!, args[1]!];
        piece = { length: Math.hypot(end[0] - x, end[1] - y), sample: lineSampler(x, y, end[0], end[1]) };
        break;
      case 'C':
        end = [args[4]!, args[5]!];
        piece = { length: polygonLength([x, y, ...args]), sample: cubicSampler(x, y, args) };
        break;
      case 'Q':
        end = [args[2]!, args[3]!];
        piece = { length: polygonLength([x, y, ...args]), sample: quadraticSampler(x, y, args) };
        break;
      case 'A':
        end = [args[5]!, args[6]!];
        piece = arcSampler(x, y, args);
        break;
      default:
        bad = t('curvesIn.badSegment', { index: String(index + 1), letter: letters[index]! });
        return;
    }
    if (kind !== 'Z' || current.pieces.length === 0 || piece.length > 0) current.pieces.push(piece);
    if (kind !== 'Z') current.nodes.push(end);
  });
  if (bad !== null) return { ok: false, error: bad };
  finish();
  return { ok: true, subpaths };
}

function polygonLength(v: readonly number[]): number {
  let sum = 0;
  for (let i = 2; i + 1 < v.length; i += 2) sum += Math.hypot(v[i]! - v[i - 2]!, v[i + 1]! - v[i - 1]!);
  return sum;
}
