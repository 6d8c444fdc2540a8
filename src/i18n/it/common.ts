import type { Messages } from '../catalog';

export default {
  'app.name': 'Ripplet',
  'app.title': 'Ripplet — curve di suddivisione che conservano la forma',
  'offline.newVersion': 'È pronta una nuova versione. Questa scheda usa ancora la versione con cui è stata aperta; ricarica per usare quella nuova.',
  'notice.reload': 'Ricarica',
} satisfies Messages;
