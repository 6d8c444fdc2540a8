import type { Messages } from '../catalog';

export default {
  'app.name': 'Ripplet',
  'app.title': 'Ripplet — curvas de subdivisión que conservan la forma',
  'offline.newVersion': 'Hay una nueva versión lista. Esta pestaña sigue con la versión con que se abrió; recarga para usar la nueva.',
  'notice.reload': 'Recargar',
} satisfies Messages;
