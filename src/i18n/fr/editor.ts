import type { Messages } from '../catalog';

export default {
  'editor.name': 'Éditeur de courbe',
  'editor.curve': 'Courbe limite',
  'editor.handle': 'Point de contrôle {n} en {point}',
  'editor.panZoom': 'Déplacer et zoomer',
  'editor.moved': 'Point {n} déplacé en {point}',
  'editor.changed': '{count} points modifiés',
  'editor.inserted': 'Point {n} inséré en {point}',
  'editor.removed': 'Point {n} supprimé',
  'editor.count': 'Le polygone a maintenant {count} points',
  'editor.selected': 'Point sélectionné',
  'editor.notANumber': '{axis} n’a pas été modifié : saisissez un nombre',
  'editor.noPoint': 'Aucun point',
  'editor.point': 'Point {n}',
  'editor.readout.undefined': 'non définie (la courbe est immobile)',
} satisfies Messages;
