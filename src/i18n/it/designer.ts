import type { Messages } from '../catalog';

export default {
  'designer.grid': 'Griglia',
  'designer.snap': 'Aggancia alla griglia',
  'designer.help.title': 'Scorciatoie da tastiera (?)',
  'designer.points': 'Punti',
  'designer.video': 'Video',
  'designer.cards': 'Le schede Punti e Video',
  'designer.hints': 'Suggerimenti',
  'designer.dismissHint': 'Chiudi il suggerimento: {name}',
  'designer.dismissThis': 'Chiudi questo suggerimento',
  'designer.hint.drag': 'Trascina un punto per cambiare la forma della curva.',
  'designer.hint.drag.name': 'trascina un punto',
  'designer.hint.slider': 'Muovi h per cambiarne la forma.',
  'designer.hint.slider.name': 'muovi h',
  'designer.hint.figure': 'Apri una figura in Figure, qui sotto.',
  'designer.hint.figure.name': 'apri una figura',
} satisfies Messages;
