import { bsplineScheme, pitolliScheme } from '../../schemes/index';
import { onPiC, series, type Figure, type FigurePart } from './figure';
import type { OverlaySpec } from '../teach/lessons';
import type { Scheme } from '../types';

const bspline = (N: number, M = 2): Scheme => bsplineScheme(N, M);
const pitolli = (h: number, M: number): Scheme => pitolliScheme(h, 2, M);
const F10 = { preset: 'paper10', interval: [-6, 6] } as const;
const NONE = {};

/** h = 0.75, 0.5, 0.25 solid, dashed, dotted, and the B-spline (h = 1) thin: Figs. 4–6. */
function hSweep(M: number): OverlaySpec[] {
  return [
    series(pitolli(0.75, M), 'solid', 'h = 0.75'),
    series(pitolli(0.5, M), 'dashed', 'h = 0.5'),
    series(pitolli(0.25, M), 'dotted', 'h = 0.25'),
    series(bspline(2, M), 'solid', `h = 1 (B-spline b₂,${M === 2 ? '₂' : '₃'})`, 'thin'),
  ];
}

function part(name: string, scheme: Scheme, rest: Partial<Omit<FigurePart, 'name' | 'design'>> = {}): FigurePart {
  return { name, design: onPiC(scheme), overlays: [], iterations: null, analysis: NONE, views: ['curve'], ...rest };
}

/** F. Pitolli, "Subdivision schemes for shape preserving approximations", Figs. 1–7. */
export const PITOLLI_FIGURES: readonly Figure[] = [
  {
    id: 'pitolli-1', paper: 'Pitolli', number: 1, title: 'B-spline curves γ_N and operators S_N f',
    caption: 'The spline curve γ_N representing the control polygon Π_c (left) and the operator S_N f with f as in (10) (right) for N = 2 (solid line), N = 3 (dashed line) and N = 4 (dotted line). The control polygon, the control points, the function f and the points (ξ_k, f(ξ_k)) with ξ_k = k + (N+1)/2 ∈ [−3.5, 3.5] are also displayed.',
    parts: [part('left', bspline(2), {
      overlays: [series(bspline(2), 'solid', 'N = 2'), series(bspline(3), 'dashed', 'N = 3'), series(bspline(4), 'dotted', 'N = 4')],
      analysis: { operator: { ...F10, schemes: [bspline(2), bspline(3), bspline(4)], styles: ['solid', 'dashed', 'dotted'] } },
      views: ['curve', 'sf'],
    })],
  },
  {
    id: 'pitolli-2', paper: 'Pitolli', number: 2, title: 'Chaikin’s algorithm',
    caption: 'The first three iterations of the Chaikin’s algorithm and the limit quadratic spline curve for the control polygon Π_c. The starting control points are displayed as circles.',
    parts: [part('iterations', bspline(2), { iterations: { last: 3 } })],
  },
  {
    id: 'pitolli-3', paper: 'Pitolli', number: 3, title: 'Chaikin against the ternary scheme (17)',
    caption: 'The first two iterations of the Chaikin’s algorithm (11) (left) and of the subdivision scheme (17) (right). The control polygon and the control points are also displayed.',
    parts: [part('left', bspline(2), { iterations: { last: 2 } }), part('right', bspline(2, 3), { iterations: { last: 2 } })],
  },
  {
    id: 'pitolli-4', paper: 'Pitolli', number: 4, title: 'Masks a_{h,2,2} and C⁰ ripplets φ_{h,2,2}',
    caption: 'Left: the coefficients of the refinement mask a_{h,2,2} (circles) for h = 0.75 (solid line), h = 0.5 (dashed line) and h = 0.25 (dotted line). Right: the C⁰-refinable function φ_{h,2,2} for the same h. For comparison, the mask a_{1,2,2} ≡ b_{2,2} and φ_{1,2,2} ≡ B₂ are also displayed (thin line).',
    parts: [part('masks', pitolli(0.75, 2), { overlays: hSweep(2), views: ['mask', 'phi'] })],
  },
  {
    id: 'pitolli-5', paper: 'Pitolli', number: 5, title: 'Masks a_{h,2,3} and C¹ ripplets φ_{h,2,3}',
    caption: 'Left: the coefficients of the refinement masks a_{h,2,3} (circles) for h = 0.75 (solid line), h = 0.5 (dashed line) and 0.25 (dotted line). Right: the C¹-refinable function φ_{h,2,3} for the same h. For comparison, the mask a_{1,2,3} ≡ b_{2,3} and φ_{1,2,3} ≡ B₂ are also displayed (thin line).',
    parts: [part('masks', pitolli(0.75, 3), { overlays: hSweep(3), views: ['mask', 'phi'] })],
  },
  {
    id: 'pitolli-6', paper: 'Pitolli', number: 6, title: 'Curves γ_{h,2,2} and γ_{h,2,3} on Π_c',
    caption: 'The C⁰-curves γ_{h,2,2} (left) and the C¹-curves γ_{h,2,3} (right) for h = 0.75 (solid line), h = 0.5 (dashed line) and h = 0.25 (dotted line) representing the control polygon Π_c. The quadratic B-spline curve is also displayed (thin line).',
    parts: [part('left', pitolli(0.75, 2), { overlays: hSweep(2) }), part('right', pitolli(0.75, 3), { overlays: hSweep(3) })],
  },
  {
    id: 'pitolli-7', paper: 'Pitolli', number: 7, title: 'S_{h,2,2} f against S_{h,2,3} f',
    caption: 'The operators S_{h,2,2} f (solid line, left) and S_{h,2,3} f (solid line, right) for h = 0.5, and the quadratic B-spline operator (dashed line, left). The function f and the points (ξ_k, f(ξ_k)) with ξ_k = k + 3/2 ∈ [−3.5, 3.5] are also displayed.',
    parts: [
      part('left', pitolli(0.5, 2), {
        overlays: [series(bspline(2), 'dashed', 'B-spline b₂,₂')],
        analysis: { operator: { ...F10, schemes: [pitolli(0.5, 2), bspline(2)], styles: ['solid', 'dashed'] } },
        views: ['sf'],
      }),
      part('right', pitolli(0.5, 3), { analysis: { operator: { ...F10, schemes: [pitolli(0.5, 3)], styles: ['solid'] } }, views: ['sf'] }),
    ],
  },
];
