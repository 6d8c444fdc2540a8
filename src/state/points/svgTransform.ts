import type { Failure } from '../result';
import { IDENTITY, type Affine } from './svgPath';
import { t } from '../../i18n/catalog';

/** m · n: the map that applies n first, then m. */
export function compose(m: Affine, n: Affine): Affine {
  return [
    m[0] * n[0] + m[2] * n[1],
    m[1] * n[0] + m[3] * n[1],
    m[0] * n[2] + m[2] * n[3],
    m[1] * n[2] + m[3] * n[3],
    m[0] * n[4] + m[2] * n[5] + m[4],
    m[1] * n[4] + m[3] * n[5] + m[5],
  ];
}

const ARITY: Readonly<Record<string, readonly number[]>> = {
  matrix: [6], translate: [1, 2], scale: [1, 2], rotate: [1, 3], skewX: [1], skewY: [1],
};

function single(name: string, args: readonly number[]): Affine {
  const rad = (deg: number) => (deg * Math.PI) / 180;
  switch (name) {
    case 'matrix':
      return args as unknown as Affine;
    case 'translate':
      return [1, 0, 0, 1, args[0]!, args[1] ?? 0];
    case 'scale':
      return [args[0]!, 0, 0, args[1] ?? args[0]!, 0, 0];
    case 'rotate': {
      const t = rad(args[0]!);
      const turn: Affine = [Math.cos(t), Math.sin(t), -Math.sin(t), Math.cos(t), 0, 0];
      if (args.length === 1) return turn;
      const [cx, cy] = [args[1]!, args[2]!];
      return compose(compose([1, 0, 0, 1, cx, cy], turn), [1, 0, 0, 1, -cx, -cy]);
    }
    case 'skewX':
      return [1, 0, Math.tan(rad(args[0]!)), 1, 0, 0];
    default:
      return [1, Math.tan(rad(args[0]!)), 0, 1, 0, 0];
  }
}

/** The map an SVG transform attribute stands for ("translate(10 20) scale(1,-1)"), or why it cannot be read. */
export function parseTransform(text: string): { readonly ok: true; readonly affine: Affine } | Failure {
  let affine = IDENTITY;
  let readable = true;
  const rest = text.replace(/([a-zA-Z]+)\s*\(([^)]*)\)/g, (_, name: string, body: string) => {
    const args = body.trim() === '' ? [] : body.trim().split(/[\s,]+/).map(Number);
    const arity = ARITY[name];
    if (arity === undefined || !arity.includes(args.length) || args.some((a) => !Number.isFinite(a))) {
      readable = false;
      return '';
    }
    affine = compose(affine, single(name, args));
    return '';
  });
  if (!readable || rest.replace(/[\s,]/g, '') !== '') return { ok: false, error: t('errors.svg.transform', { text: text.trim().slice(0, 60) }) };
  return { ok: true, affine };
}
