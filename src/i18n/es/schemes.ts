import type { Messages } from '../catalog';

export default {
  'schemes.bspline': 'B-spline',
  'schemes.pitolli': 'Pitolli',
  'schemes.pitolli.choice': 'Familia h de Pitolli',
  'schemes.gpp2': 'GPP (m, h)',
  'schemes.gpp4': 'GPP (m, h, l)',
  'schemes.custom': 'Máscara personalizada',
  'schemes.fourpoint': 'Cuatro puntos (Dyn–Levin–Gregory)',
} satisfies Messages;
