import type { Messages } from '../catalog';

export default {
  'change.figureClosed': 'se cerró {figure}',
  'change.pins': { one: 'se quitó {count} curva fijada', other: 'se quitaron {count} curvas fijadas' },
  'change.sweepStopped': 'el recorrido de h se detuvo',
  'change.newDesign': 'Se abrió un diseño nuevo',
  'change.opened': 'Se abrió {source} (Deshacer vuelve atrás)',
  'change.removed': '{opened}: {removed}, porque pertenecían al diseño anterior',
  'change.undoneFigure': 'Se cerró {figure}: Deshacer volvió al diseño anterior (Rehacer la abre de nuevo)',
  'change.figureAgain': '{figure} está abierta de nuevo',
  'change.otherFamily': 'Se cerró {figure}: muestra el esquema {scheme}',
  'change.sameDesign': 'Se abrió {source}: es el diseño que ya se muestra',
  'change.theLink': 'el enlace',
  'change.beforeLink': 'Antes del enlace',
  'change.kept': "Se abrió {opened}. El diseño que reemplazó se guarda en Diseños guardados → '{name}'; Deshacer también lo recupera.",
  'change.notKept': 'Se abrió {opened}. El diseño que reemplazó no se pudo guardar en Diseños guardados ({error}); Deshacer lo recupera mientras esta pestaña siga abierta.',
  'change.sweepNone': 'el recorrido de {param} se detuvo: un esquema {scheme} no tiene {param}',
  'change.sweepTwins': 'el recorrido de {param} continúa como {param} = {values}, las mismas máscaras que {from} = {before} antes',
  'change.sweepDefault': 'el recorrido de {param} recorre ahora {param} = {values}: {from} = {before} está fuera del rango de este esquema',
  'change.levelCapped': 'el nivel {wanted} dibujaría {count} puntos; se dibuja el nivel {cap}',
  'change.pin': 'Fijada {pin}: {label}',
} satisfies Messages;
