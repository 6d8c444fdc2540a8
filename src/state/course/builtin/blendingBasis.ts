import type { Lesson } from '../lesson';

/** Lesson 4: the blending B-basis on an interval (Gori–Pezza–Pitolli). */
export const blendingBasis: Lesson = {
  format: 'ripplet-lesson/1',
  title: 'The blending B-basis on an interval',
  summary: 'From the shifts of a totally positive φ to the B-basis of Gori, Pezza and Pitolli (GPP §2–4, Figs. 1–2).',
  steps: [
    {
      title: 'A family of dilation 2',
      cite: 'GPP §2, (16)–(17)',
      text: 'The masks $a_j = 2^{-h} ( C(m + 1, j) + 4 (2^{h - m} - 1) C(m - 1, j - 1) )$ of (17) have dilation 2; $h = m$ is the B-spline. For $h > m - 1$ the refinable function is totally positive.',
      state: 'family=gpp&m=3&h=4&closed=1&ends=free&level=auto',
      task: {
        text: 'Change $h$ and keep φ totally positive, with φ at least 0.',
        checks: [{ check: 'totally-positive' }, { check: 'phi-nonnegative' }, { check: 'param-range', args: { param: 'h', min: 2.01, max: 3.99 } }],
        hints: ['The range is h > m − 1 = 2; h = 4 is where you start.', 'Try h = 3: the mask changes, φ stays a ripplet.'],
      },
    },
    {
      title: 'A B-basis on [0, 4]',
      cite: 'GPP §3, Fig. 1',
      text: 'On an interval $[α, β]$ the shifts $φ(x - i)$ are totally positive and sum to one, but they are not a **B-basis**. Eliminating at each end (Carnicer–Peña) gives the blending B-basis $Φ^B_{3,4}$ (solid), drawn with the shifts $Φ_{3,4}$ (dashed).',
      state: 'fig=gpp-1',
      task: {
        text: 'Keep the B-basis shown and raise the degree: set $m = 4$ (and $h$ above $m - 1$).',
        checks: [{ check: 'bbasis-shown' }, { check: 'param-range', args: { param: 'm', min: 4, max: 4 } }],
        hints: ['The m control stands beside h.', 'Set m to 4; h = 4 is still above m − 1 = 3.'],
      },
    },
    {
      title: 'k = 4: Φ_{5,6,2}',
      cite: 'GPP §4, Fig. 2',
      text: 'The family (20) adds a third binomial term and a parameter $l$. Fig. 2 shows its blending B-basis on $[0, 6]$.',
      state: 'fig=gpp-2',
    },
  ],
};
