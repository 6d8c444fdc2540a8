import type { Messages } from '../catalog';

export default {
  'notices.dismiss': 'Chiudi',
  'notices.linkNotOpened': 'Il link non è stato aperto: {error}. Il disegno resta com’era.',
  'notices.viewNotApplied': 'La vista del link non è stata applicata: {error}',
  'notices.workerFallback': 'Qui non è stato possibile avviare i web worker ({reason}). Ripplet calcola invece in questa pagina, con gli stessi limiti; le scene grandi possono rispondere più lentamente.',
  'notices.otherTab': 'Un’altra scheda ha salvato un disegno diverso alle {time}. Vengono conservati entrambi: ogni scheda salva automaticamente il proprio, e Ripplet aperto senza link offre l’altro.',
  'notices.unsavedTab': 'Scheda non salvata, {time}',
  'notices.notKept': 'Il disegno di una scheda chiusa non è stato conservato in Disegni salvati ({error}); resta nella memoria di questo browser e verrà offerto di nuovo la prossima volta.',
  'notices.keptTabs': { one: 'Conservato in Disegni salvati il disegno non salvato di una scheda chiusa: {names}.', other: 'Conservati in Disegni salvati i disegni non salvati di {count} schede chiuse: {names}.' },
  'notices.closedTabsSaved': '{text} I disegni delle schede chiuse sono in Disegni salvati.',
  'notices.reopenOffer': 'L’offerta di riaprire le schede chiuse',
  'notices.opened': 'Aperto ‘{name}’ (Annulla torna indietro)',
} satisfies Messages;
