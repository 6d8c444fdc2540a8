import type { Messages } from '../catalog';

export default {
  'app.name': 'Ripplet',
  'app.title': 'Ripplet — courbes de subdivision qui préservent la forme',
  'offline.newVersion': 'Une nouvelle version est prête. Cet onglet utilise encore la version avec laquelle il a été ouvert ; rechargez pour utiliser la nouvelle.',
  'notice.reload': 'Recharger',
} satisfies Messages;
