import type { Messages } from '../catalog';

export default {
  'schemes.bspline': 'B-spline',
  'schemes.pitolli': 'Pitolli',
  'schemes.pitolli.choice': 'Famille h de Pitolli',
  'schemes.gpp2': 'GPP (m, h)',
  'schemes.gpp4': 'GPP (m, h, l)',
  'schemes.custom': 'Masque personnalisé',
  'schemes.fourpoint': 'Quatre points (Dyn–Levin–Gregory)',
} satisfies Messages;
