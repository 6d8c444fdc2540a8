import type { Messages } from '../catalog';

export default {
  'designer.grid': 'Cuadrícula',
  'designer.snap': 'Ajustar a la cuadrícula',
  'designer.help.title': 'Atajos de teclado (?)',
  'designer.points': 'Puntos',
  'designer.video': 'Vídeo',
  'designer.cards': 'Las tarjetas Puntos y Vídeo',
  'designer.hints': 'Sugerencias',
  'designer.dismissHint': 'Cerrar la sugerencia: {name}',
  'designer.dismissThis': 'Cerrar esta sugerencia',
  'designer.hint.drag': 'Arrastra un punto para cambiar la forma de la curva.',
  'designer.hint.drag.name': 'arrastra un punto',
  'designer.hint.slider': 'Mueve h para cambiar su forma.',
  'designer.hint.slider.name': 'mueve h',
  'designer.hint.figure': 'Abre una figura en Figuras, más abajo.',
  'designer.hint.figure.name': 'abre una figura',
} satisfies Messages;
