import type { Messages } from '../catalog';

export default {
  'layout.intro': 'Trascina i punti di controllo, cambia h e guarda la curva, la funzione raffinabile φ e la maschera seguirli.',
  'layout.toolbar': 'Barra degli strumenti',
  'layout.editor': 'Editor',
  'layout.controls': 'Comandi',
  'layout.details': 'Dettagli',
  'layout.properties': 'Proprietà',
  'layout.teaching': 'Didattica',
  'layout.figures': 'Figure',
  'layout.analysis': 'Funzione e B-base',
  'layout.shape': 'Controlli di forma',
  'layout.tools': 'Strumenti di disegno',
  'layout.panel.properties': 'Il pannello Proprietà',
  'layout.panel.figures': 'Il pannello Figure',
  'layout.panel.analysis': 'Il pannello Funzione e B-base',
  'layout.panel.shape': 'Il pannello Controlli di forma',
  'layout.panel.operator': 'Il grafico S f della figura',
  'layout.operator.figure': 'Operatore S f della figura',
  'layout.operator.left': 'Operatore S f (sinistra)',
  'layout.loadError': '{what} non è stato caricato ({reason}). Controlla la connessione e ricarica la pagina.',
  'layout.reload': 'Ricarica',
} satisfies Messages;
