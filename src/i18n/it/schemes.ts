import type { Messages } from '../catalog';

export default {
  'schemes.bspline': 'B-spline',
  'schemes.pitolli': 'Pitolli',
  'schemes.pitolli.choice': 'Famiglia h di Pitolli',
  'schemes.gpp2': 'GPP (m, h)',
  'schemes.gpp4': 'GPP (m, h, l)',
  'schemes.custom': 'Maschera personalizzata',
  'schemes.fourpoint': 'Quattro punti (Dyn–Levin–Gregory)',
} satisfies Messages;
