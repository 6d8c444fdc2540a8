import type { Lesson } from '../lesson';

/** Lesson 3: total positivity, variation diminishing and shape preservation, on curves and on S f (Pitolli §1 and §3). */
export const shapePreservation: Lesson = {
  format: 'ripplet-lesson/1',
  title: 'Total positivity and shape preservation',
  summary: 'Variation diminishing curves and the shape-preserving operator S f (Pitolli §1 and §3, Figs. 1 and 7).',
  steps: [
    {
      title: 'Variation diminishing',
      cite: 'Pitolli §1, (2)–(4)',
      text: 'A normalised, variation diminishing basis gives curves $γ(x) = \\sum_i P_i u_i(x)$ that cross any straight line **no more often** than their control polygon does. Pitolli’s ripplets are totally positive, so their shifts are such a basis.',
      state: 'family=pitolli&h=0.5&N=2&M=3&closed=1&ends=free&level=auto',
      task: {
        text: 'Draw a line across the drawing with the **Line tool** and compare how often it crosses the polygon and the curve.',
        checks: [{ check: 'variation-diminishing' }],
        hints: ['The Line tool is in the Shape checks card, under the editor.', 'Turn the Line tool on, then press on the drawing and drag: the line follows.'],
      },
    },
    {
      title: 'B-spline curves and operators',
      cite: 'Pitolli §2, Fig. 1',
      text: 'Fig. 1 shows the spline curves $γ_N$ for $N = 2, 3, 4$ on $Π_c$ and the operators $S_N f$ for the $f$ of (10). With $ξ_k = k + (N + 1)/2$ the operator (6) $S f = \\sum_k f(ξ_k) u_k$ reproduces $x$ (5), so it keeps the monotonicity and convexity of $f$.',
      state: 'fig=pitolli-1',
    },
    {
      title: 'S f for the ripplets',
      cite: 'Pitolli §3, (27)–(28), Fig. 7',
      text: 'For $N \\ge 5 - M$ the monomial $x$ is $\\sum_k (k + (N + 1)/2) φ(x - k)$ (27), so the operator (28) is shape preserving. Fig. 7 compares $S_{0.5,2,2} f$ with $S_{0.5,2,3} f$.',
      state: 'fig=pitolli-7',
    },
    {
      title: 'Keep the monotonicity',
      cite: 'Pitolli §3, (27)–(28)',
      text: 'Here $N = 2$ and $M = 2$, so $N < 5 - M$: the scheme reproduces only constants and no theorem says that $S f$ keeps the shape of $f$. Function mode draws $S f$ for the monotone ramp.',
      state: 'family=pitolli&h=0.5&N=2&M=2&closed=1&ends=free&level=auto&fn=ramp',
      task: {
        text: 'Change the scheme so that (27) holds, and check that $S f$ keeps the monotonicity of $f$.',
        checks: [{ check: 'reproduces-linear' }, { check: 'sf-monotone' }],
        hints: ['(27) needs N ≥ 5 − M: raise M or N.', 'Set M to 3: then N = 2 = 5 − M, and the Properties panel says S f is shape preserving.'],
      },
    },
  ],
};
