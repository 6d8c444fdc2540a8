import type { Messages } from '../catalog';

export default {
  'notices.dismiss': 'Fermer',
  'notices.linkNotOpened': 'Le lien n’a pas été ouvert : {error}. Le dessin reste tel quel.',
  'notices.viewNotApplied': 'La vue du lien n’a pas été appliquée : {error}',
  'notices.workerFallback': 'Les web workers n’ont pas pu démarrer ici ({reason}). Ripplet calcule dans cette page, avec les mêmes limites ; les grandes scènes peuvent répondre plus lentement.',
  'notices.otherTab': 'Un autre onglet a enregistré un dessin différent à {time}. Les deux sont conservés : chaque onglet enregistre automatiquement le sien, et Ripplet ouvert sans lien propose l’autre.',
  'notices.unsavedTab': 'Onglet non enregistré, {time}',
  'notices.notKept': 'Le dessin d’un onglet fermé n’a pas pu être conservé dans Dessins enregistrés ({error}) ; il reste dans le stockage de ce navigateur et sera proposé à nouveau la prochaine fois.',
  'notices.keptTabs': { one: 'Dessin non enregistré d’un onglet fermé conservé dans Dessins enregistrés : {names}.', other: 'Dessins non enregistrés de {count} onglets fermés conservés dans Dessins enregistrés : {names}.' },
  'notices.closedTabsSaved': '{text} Les dessins des onglets fermés sont dans Dessins enregistrés.',
  'notices.reopenOffer': 'La proposition de rouvrir les onglets fermés',
  'notices.opened': '« {name} » ouvert (Annuler revient en arrière)',
} satisfies Messages;
