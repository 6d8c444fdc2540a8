import type { Message, MessageKey } from '../catalog';

export default {
  'element.region.editor': 'Editor',
  'element.region.controls': 'Controles',
  'element.notAppliedAttributes': 'Los atributos no se aplicaron: {reason}.',
  'embed.elementButton': 'Elemento',
  'embed.elementButtonTitle': 'Copia un elemento <ripplet-editor> con este diseño, para una página que carga element.js (sin iframe)',
  'embed.elementField': 'Código del elemento',
  'embed.elementCopied': 'Código del elemento copiado: pega <script> y <ripplet-editor> en una página web o de un curso',
  'embed.elementSelected': 'El código del elemento está seleccionado en el campo junto a la barra de herramientas: pulsa Ctrl+C (⌘C) para copiarlo',
} satisfies Partial<Record<MessageKey, Message>>;
