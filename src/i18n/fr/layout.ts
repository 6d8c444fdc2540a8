import type { Messages } from '../catalog';

export default {
  'layout.intro': 'Faites glisser les points de contrôle, changez h et regardez la courbe, la fonction raffinable φ et le masque suivre.',
  'layout.toolbar': 'Barre d’outils',
  'layout.editor': 'Éditeur',
  'layout.controls': 'Commandes',
  'layout.details': 'Détails',
  'layout.properties': 'Propriétés',
  'layout.teaching': 'Enseignement',
  'layout.figures': 'Figures',
  'layout.analysis': 'Fonction et B-base',
  'layout.shape': 'Contrôles de forme',
  'layout.tools': 'Outils de dessin',
  'layout.panel.properties': 'Le panneau Propriétés',
  'layout.panel.figures': 'Le panneau Figures',
  'layout.panel.analysis': 'Le panneau Fonction et B-base',
  'layout.panel.shape': 'Le panneau Contrôles de forme',
  'layout.panel.operator': 'Le graphique S f de la figure',
  'layout.operator.figure': 'Opérateur S f de la figure',
  'layout.operator.left': 'Opérateur S f (gauche)',
  'layout.loadError': '{what} n’a pas pu être chargé ({reason}). Vérifiez la connexion et rechargez la page.',
  'layout.reload': 'Recharger',
} satisfies Messages;
