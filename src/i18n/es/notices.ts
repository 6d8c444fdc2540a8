import type { Messages } from '../catalog';

export default {
  'notices.dismiss': 'Cerrar',
  'notices.linkNotOpened': 'El enlace no se abrió: {error}. El diseño queda como estaba.',
  'notices.viewNotApplied': 'No se aplicó la vista del enlace: {error}',
  'notices.workerFallback': 'Aquí no se pudieron iniciar los web workers ({reason}). Ripplet calcula en esta página, con los mismos límites; las escenas grandes pueden responder más despacio.',
  'notices.otherTab': 'Otra pestaña guardó un diseño distinto a las {time}. Se conservan ambos: cada pestaña guarda el suyo automáticamente, y Ripplet abierto sin enlace ofrece el otro.',
  'notices.unsavedTab': 'Pestaña sin guardar, {time}',
  'notices.notKept': 'El diseño de una pestaña cerrada no se pudo conservar en Diseños guardados ({error}); queda en el almacenamiento de este navegador y se ofrecerá de nuevo la próxima vez.',
  'notices.keptTabs': { one: 'Se conservó en Diseños guardados el diseño sin guardar de una pestaña cerrada: {names}.', other: 'Se conservaron en Diseños guardados los diseños sin guardar de {count} pestañas cerradas: {names}.' },
  'notices.closedTabsSaved': '{text} Los diseños de las pestañas cerradas están en Diseños guardados.',
  'notices.reopenOffer': 'La oferta de reabrir las pestañas cerradas',
  'notices.opened': 'Abierto «{name}» (Deshacer vuelve atrás)',
} satisfies Messages;
