import type { Messages } from '../catalog';

export default {
  'editor.name': 'Editor della curva',
  'editor.curve': 'Curva limite',
  'editor.handle': 'Punto di controllo {n} in {point}',
  'editor.panZoom': 'Sposta e ingrandisci',
  'editor.moved': 'Punto {n} spostato in {point}',
  'editor.changed': '{count} punti modificati',
  'editor.inserted': 'Punto {n} inserito in {point}',
  'editor.removed': 'Punto {n} rimosso',
  'editor.count': 'Il poligono ha ora {count} punti',
  'editor.selected': 'Punto selezionato',
  'editor.notANumber': '{axis} non è stato modificato: scrivi un numero',
  'editor.noPoint': 'Nessun punto',
  'editor.point': 'Punto {n}',
  'editor.readout.undefined': 'non definita (la curva è ferma)',
} satisfies Messages;
