import type { Messages } from '../catalog';

export default {
  'legend.readout': 'cálculo {compute} · dibujo {draw} · {count} puntos de la curva',
  'legend.curveSame': 'curva límite, {label}',
  'legend.curveUnknown': 'curva límite (su continuidad no se muestra)',
  'legend.curve': 'curva límite',
  'legend.curveDiscontinuous': 'límite: no continuo, dibujado con sus puntos exactos, sin unir',
  'legend.curveUnbounded': 'sin curva límite: φ no está acotada (los puntos crecen con el nivel)',
  'legend.polygon': 'polígono de control',
  'legend.levels': 'polígonos de cada nivel',
  'legend.level0': 'nivel 0: el polígono de control',
  'legend.levelFainter': 'polígono del nivel {level} (los niveles anteriores más tenues)',
  'legend.level': 'polígono del nivel {level}',
  'legend.comb': 'peine de curvatura',
  'legend.lost': 'convexidad perdida aquí',
  'legend.name': 'Leyenda del editor',
} satisfies Messages;
