/** The scheme families' names, as the Scheme selector and the legends show them (src/schemes). */
export default {
  'schemes.bspline': 'B-spline',
  'schemes.pitolli': 'Pitolli',
  'schemes.pitolli.choice': 'Pitolli h-family',
  'schemes.gpp2': 'GPP (m, h)',
  'schemes.gpp4': 'GPP (m, h, l)',
  'schemes.custom': 'Custom mask',
  'schemes.fourpoint': 'Four-point (Dyn–Levin–Gregory)',
} as const;
