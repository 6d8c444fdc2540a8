import type { Message, MessageKey } from '../catalog';

export default {
  'element.region.editor': 'Editor',
  'element.region.controls': 'Controlli',
  'element.notAppliedAttributes': 'Gli attributi non sono stati applicati: {reason}.',
  'embed.elementButton': 'Elemento',
  'embed.elementButtonTitle': 'Copia un elemento <ripplet-editor> con questo disegno, per una pagina che carica element.js (senza iframe)',
  'embed.elementField': 'Codice dell’elemento',
  'embed.elementCopied': 'Codice dell’elemento copiato: incolla <script> e <ripplet-editor> in una pagina web o di un corso',
  'embed.elementSelected': 'Il codice dell’elemento è selezionato nel campo accanto alla barra degli strumenti: premi Ctrl+C (⌘C) per copiarlo',
} satisfies Partial<Record<MessageKey, Message>>;
