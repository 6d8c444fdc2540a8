import type { Messages } from '../catalog';

export default {
  'layout.intro': 'Arrastra los puntos de control, cambia h y observa cómo la curva, la función refinable φ y la máscara los siguen.',
  'layout.toolbar': 'Barra de herramientas',
  'layout.editor': 'Editor',
  'layout.controls': 'Controles',
  'layout.details': 'Detalles',
  'layout.properties': 'Propiedades',
  'layout.teaching': 'Enseñanza',
  'layout.figures': 'Figuras',
  'layout.analysis': 'Función y B-base',
  'layout.shape': 'Comprobaciones de forma',
  'layout.tools': 'Herramientas de diseño',
  'layout.panel.properties': 'El panel Propiedades',
  'layout.panel.figures': 'El panel Figuras',
  'layout.panel.analysis': 'El panel Función y B-base',
  'layout.panel.shape': 'El panel Comprobaciones de forma',
  'layout.panel.operator': 'La gráfica S f de la figura',
  'layout.operator.figure': 'Operador S f de la figura',
  'layout.operator.left': 'Operador S f (izquierda)',
  'layout.loadError': 'No se pudo cargar {what} ({reason}). Comprueba la conexión y recarga la página.',
  'layout.reload': 'Recargar',
} satisfies Messages;
