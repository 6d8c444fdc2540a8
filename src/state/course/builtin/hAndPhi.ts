import type { Lesson } from '../lesson';

/** Lesson 1: what the shape parameter h of Pitolli's family (25) does to φ and to the curve. */
export const hAndPhi: Lesson = {
  format: 'ripplet-lesson/1',
  title: 'What h does to a curve and to φ',
  summary: 'Pitolli’s shape parameter h, from the mask (25) to the ripplet φ and the curve γ (Pitolli §3, Figs. 4 and 6).',
  steps: [
    {
      title: 'One mask, one parameter',
      cite: 'Pitolli §3, (24)–(25)',
      text: 'Pitolli’s masks blend two B-spline masks:\n\n$a_{k} = h b_{k,N,M} + (1 - h) b_{k-1,M+N-4,M}$\n\nwith $0 \\le h \\le 1$. At $h = 1$ the mask is the B-spline’s and the curve is the quadratic spline; as $h$ falls, the two end coefficients shrink and φ, the **ripplet** the scheme refines towards, grows narrower.',
      state: 'family=pitolli&h=0.75&N=2&M=2&closed=1&ends=free&level=auto',
      task: {
        text: 'Move the **h** slider down to about $h = 0.25$ and watch φ and the mask follow.',
        checks: [{ check: 'param-range', args: { param: 'h', min: 0.2, max: 0.3 } }],
        hints: ['The h slider is in the Controls, beside the editor; its field takes a typed value too.', 'Type 0.25 into the h field and press Enter.'],
      },
    },
    {
      title: 'h shapes the ripplet',
      cite: 'Pitolli §3, Fig. 4',
      text: 'Fig. 4 draws the masks $a_{h,2,2}$ and the $C^0$ ripplets $φ_{h,2,2}$ for $h = 0.75, 0.5, 0.25$, with the B-spline $B_2$ ($h = 1$) thin. Every mask is positive, symmetric and bell-shaped, so every φ is a ripplet: it is **totally positive** for each $h$ in $[0, 1]$.',
      state: 'fig=pitolli-4',
      task: {
        text: 'Check that φ stays a ripplet: make sure φ is at least 0 and a paper proves it totally positive, for an $h$ of your choice in $[0, 1]$.',
        checks: [{ check: 'phi-nonnegative' }, { check: 'totally-positive' }],
        hints: ['Any h from 0 to 1 will do: that is the range Pitolli proves.', 'The Properties panel says which paper proves it, and for which range of h.'],
      },
    },
    {
      title: 'h shapes the curve',
      cite: 'Pitolli §3, Fig. 6',
      text: 'On the polygon $Π_c$ the curves $γ_{h,2,2}$ (left) cut the corners more sharply as $h$ falls, while $γ_{h,2,3}$ (right) stay $C^1$. The curve follows its control polygon more closely for small $h$: that is what a *shape parameter* does.',
      state: 'fig=pitolli-6',
    },
    {
      title: 'Convex in, convex out',
      cite: 'Pitolli §1, (2)–(4)',
      text: 'Because φ is a continuous ripplet, a **convex** control polygon gives a convex curve, whatever $h$ in $[0, 1]$. $Π_c$ is not convex: its middle point $(1/2, 2/3)$ points inwards.',
      state: 'family=pitolli&h=0.5&N=2&M=3&closed=1&ends=free&level=auto',
      task: {
        text: 'Drag the middle control point outwards until the polygon is convex; then check that the curve is convex too.',
        checks: [{ check: 'polygon-convex' }, { check: 'curve-convex' }],
        hints: ['The third point is the one at (0.5, 0.67).', 'Drag it to the right of the line through (1, 0) and (1, 1), for instance to (1.3, 0.5).'],
      },
    },
  ],
};
