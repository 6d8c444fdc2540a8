import type { Messages } from '../catalog';

export default {
  'legend.readout': 'calcolo {compute} · disegno {draw} · {count} punti della curva',
  'legend.curveSame': 'curva limite, {label}',
  'legend.curveUnknown': 'curva limite (la sua continuità non è mostrata)',
  'legend.curve': 'curva limite',
  'legend.curveDiscontinuous': 'limite: non continuo, disegnato con i suoi punti esatti, non uniti',
  'legend.curveUnbounded': 'nessuna curva limite: φ non è limitata (i punti crescono con il livello)',
  'legend.polygon': 'poligono di controllo',
  'legend.levels': 'poligoni dei livelli',
  'legend.level0': 'livello 0: il poligono di controllo',
  'legend.levelFainter': 'poligono del livello {level} (i livelli precedenti più tenui)',
  'legend.level': 'poligono del livello {level}',
  'legend.comb': 'pettine di curvatura',
  'legend.lost': 'convessità persa qui',
  'legend.name': 'Legenda dell’editor',
} satisfies Messages;
