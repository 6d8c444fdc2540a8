import type { Lesson } from '../lesson';

/** Lesson 2: the dilation M and the smoothness of φ (Pitolli Figs. 3–6). */
export const dilation: Lesson = {
  format: 'ripplet-lesson/1',
  title: 'The dilation M and smoothness',
  summary: 'Binary against ternary refinement: M = 2 gives C⁰ ripplets, M = 3 gives C¹ ones (Pitolli §2–3, Figs. 3–6).',
  steps: [
    {
      title: 'Two refinements',
      cite: 'Pitolli §2, (11), (17), Fig. 3',
      text: 'Chaikin’s algorithm (11) replaces each edge by **two** new points, a dilation $M = 2$; the scheme (17) puts **three** points on each edge, $M = 3$. Compare the first two iterations on the left and on the right.',
      state: 'fig=pitolli-3',
    },
    {
      title: 'M = 2: C⁰ ripplets',
      cite: 'Pitolli §3, Fig. 4',
      text: 'With $N = 2$ and $M = 2$ the mask (25) has $(M - 1)(N + 1) + 1 = 4$ coefficients. For $0 < h < 1$ the ripplets $φ_{h,2,2}$ are continuous but have corners: they are $C^0$, not $C^1$.',
      state: 'fig=pitolli-4',
    },
    {
      title: 'M = 3: C¹ ripplets',
      cite: 'Pitolli §3, Fig. 5',
      text: 'With $M = 3$ the mask has 7 coefficients and the ripplets $φ_{h,2,3}$ are $C^1$ for every $h$ in Fig. 5. Look at the Properties panel: it says how smooth φ is and which test shows it.',
      state: 'fig=pitolli-5',
    },
    {
      title: 'Make it C¹',
      cite: 'Pitolli §3, (24)–(25)',
      text: 'Here is $φ_{0.5,2,2}$: continuous, with corners. Same $h$, same $N$: only the dilation has to change.',
      state: 'family=pitolli&h=0.5&N=2&M=2&closed=1&ends=free&level=auto',
      task: {
        text: 'Make φ $C^1$ with $M = 3$.',
        checks: [{ check: 'param-range', args: { param: 'M', min: 3, max: 3 } }, { check: 'phi-smooth', args: { r: 1 } }],
        hints: ['The dilation is the M control, beside h.', 'Set M to 3: the mask grows to 7 coefficients and φ loses its corners.'],
      },
    },
    {
      title: 'Side by side',
      cite: 'Pitolli §3, Fig. 6',
      text: 'The $C^0$ curves $γ_{h,2,2}$ cut the corners of $Π_c$ sharply; the $C^1$ curves $γ_{h,2,3}$ round them. Both follow the polygon more closely as $h$ falls.',
      state: 'fig=pitolli-6',
    },
  ],
};
