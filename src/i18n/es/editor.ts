import type { Messages } from '../catalog';

export default {
  'editor.name': 'Editor de la curva',
  'editor.curve': 'Curva límite',
  'editor.handle': 'Punto de control {n} en {point}',
  'editor.panZoom': 'Desplazar y ampliar',
  'editor.moved': 'Punto {n} movido a {point}',
  'editor.changed': '{count} puntos cambiados',
  'editor.inserted': 'Punto {n} insertado en {point}',
  'editor.removed': 'Punto {n} eliminado',
  'editor.count': 'El polígono tiene ahora {count} puntos',
  'editor.selected': 'Punto seleccionado',
  'editor.notANumber': '{axis} no se cambió: escribe un número',
  'editor.noPoint': 'Ningún punto',
  'editor.point': 'Punto {n}',
  'editor.readout.undefined': 'no definida (la curva está quieta)',
} satisfies Messages;
