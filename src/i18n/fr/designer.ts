import type { Messages } from '../catalog';

export default {
  'designer.grid': 'Grille',
  'designer.snap': 'Aimanter à la grille',
  'designer.help.title': 'Raccourcis clavier (?)',
  'designer.points': 'Points',
  'designer.video': 'Vidéo',
  'designer.cards': 'Les cartes Points et Vidéo',
  'designer.hints': 'Astuces',
  'designer.dismissHint': 'Fermer l’astuce : {name}',
  'designer.dismissThis': 'Fermer cette astuce',
  'designer.hint.drag': 'Faites glisser un point pour changer la forme de la courbe.',
  'designer.hint.drag.name': 'faire glisser un point',
  'designer.hint.slider': 'Déplacez h pour changer sa forme.',
  'designer.hint.slider.name': 'déplacer h',
  'designer.hint.figure': 'Ouvrez une figure dans Figures, plus bas.',
  'designer.hint.figure.name': 'ouvrir une figure',
} satisfies Messages;
