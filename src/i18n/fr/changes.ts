import type { Messages } from '../catalog';

export default {
  'change.figureClosed': '{figure} a été fermée',
  'change.pins': { one: '{count} courbe épinglée retirée', other: '{count} courbes épinglées retirées' },
  'change.sweepStopped': 'le balayage de h s’est arrêté',
  'change.newDesign': 'Un nouveau dessin a été ouvert',
  'change.opened': 'Ouvert : {source} (Annuler revient en arrière)',
  'change.removed': '{opened} : {removed}, car ils appartenaient au dessin précédent',
  'change.undoneFigure': '{figure} a été fermée : Annuler est revenu au dessin d’avant (Rétablir la rouvre)',
  'change.figureAgain': '{figure} est de nouveau ouverte',
  'change.otherFamily': '{figure} a été fermée : elle montre le schéma {scheme}',
  'change.sameDesign': 'Ouvert : {source} ; c’est le dessin déjà affiché',
  'change.theLink': 'le lien',
  'change.beforeLink': 'Avant le lien',
  'change.kept': "Ouvert : {opened}. Le dessin remplacé est conservé dans Dessins enregistrés → '{name}' ; Annuler le ramène aussi.",
  'change.notKept': 'Ouvert : {opened}. Le dessin remplacé n’a pas pu être conservé dans Dessins enregistrés ({error}) ; Annuler le ramène tant que cet onglet reste ouvert.',
  'change.sweepNone': 'le balayage de {param} s’est arrêté : un schéma {scheme} n’a pas de {param}',
  'change.sweepTwins': 'le balayage de {param} continue avec {param} = {values}, les mêmes masques que {from} = {before} auparavant',
  'change.sweepDefault': 'le balayage de {param} parcourt maintenant {param} = {values} : {from} = {before} est hors de l’intervalle de ce schéma',
  'change.levelCapped': 'le niveau {wanted} dessinerait {count} points ; niveau {cap} dessiné',
  'change.pin': 'Épinglée {pin} : {label}',
} satisfies Messages;
