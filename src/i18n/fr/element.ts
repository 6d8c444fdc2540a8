import type { Message, MessageKey } from '../catalog';

export default {
  'element.region.editor': 'Éditeur',
  'element.region.controls': 'Commandes',
  'element.notAppliedAttributes': 'Les attributs n’ont pas été appliqués : {reason}.',
  'embed.elementButton': 'Élément',
  'embed.elementButtonTitle': 'Copier un élément <ripplet-editor> avec ce dessin, pour une page qui charge element.js (sans iframe)',
  'embed.elementField': 'Code de l’élément',
  'embed.elementCopied': 'Code de l’élément copié : collez <script> et <ripplet-editor> dans une page web ou de cours',
  'embed.elementSelected': 'Le code de l’élément est sélectionné dans le champ à côté de la barre d’outils : appuyez sur Ctrl+C (⌘C) pour le copier',
} satisfies Partial<Record<MessageKey, Message>>;
