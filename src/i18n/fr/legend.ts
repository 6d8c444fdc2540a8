import type { Messages } from '../catalog';

export default {
  'legend.readout': 'calcul {compute} · tracé {draw} · {count} points de courbe',
  'legend.curveSame': 'courbe limite, {label}',
  'legend.curveUnknown': 'courbe limite (sa continuité n’est pas établie)',
  'legend.curve': 'courbe limite',
  'legend.curveDiscontinuous': 'limite : non continue, tracée par ses points exacts, non reliés',
  'legend.curveUnbounded': 'pas de courbe limite : φ n’est pas bornée (les points croissent avec le niveau)',
  'legend.polygon': 'polygone de contrôle',
  'legend.levels': 'polygones des niveaux',
  'legend.level0': 'niveau 0 : le polygone de contrôle',
  'legend.levelFainter': 'polygone du niveau {level} (niveaux précédents plus pâles)',
  'legend.level': 'polygone du niveau {level}',
  'legend.comb': 'peigne de courbure',
  'legend.lost': 'convexité perdue ici',
  'legend.name': 'Légende de l’éditeur',
} satisfies Messages;
