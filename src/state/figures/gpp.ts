import { gppScheme } from '../../schemes/index';
import { onPiC, type Figure } from './figure';

/** L. Gori, L. Pezza, F. Pitolli, "A class of totally positive blending B-bases", Figs. 1–2. */
export const GPP_FIGURES: readonly Figure[] = [
  {
    id: 'gpp-1', paper: 'Gori–Pezza–Pitolli', number: 1, title: 'The blending B-basis of Φ_{3,4} on [0, 4]',
    caption: 'The blending B-basis Φ^B_{3,4} (solid line) and the blending TP basis Φ_{3,4} (dashed line) in the interval [0, 4].',
    parts: [{
      name: 'basis', design: onPiC(gppScheme(3, 4)), overlays: [], iterations: null,
      analysis: { bbasis: { alpha: 0, beta: 4 } }, views: ['bbasis'],
    }],
  },
  {
    id: 'gpp-2', paper: 'Gori–Pezza–Pitolli', number: 2, title: 'The blending B-basis of Φ_{5,6,2} on [0, 6]',
    caption: 'The blending B-basis Φ^B_{5,6,2} (solid line) and the blending TP basis Φ_{5,6,2} (dashed line) in the interval [0, 6].',
    parts: [{
      name: 'basis', design: onPiC(gppScheme(5, 6, 2)), overlays: [], iterations: null,
      analysis: { bbasis: { alpha: 0, beta: 6 } }, views: ['bbasis'],
    }],
  },
];
