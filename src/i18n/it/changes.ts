import type { Messages } from '../catalog';

export default {
  'change.figureClosed': '{figure} è stata chiusa',
  'change.pins': { one: '{count} curva fissata rimossa', other: '{count} curve fissate rimosse' },
  'change.sweepStopped': 'la variazione di h si è fermata',
  'change.newDesign': 'È stato aperto un nuovo disegno',
  'change.opened': 'Aperto {source} (Annulla torna indietro)',
  'change.removed': '{opened}: {removed}, perché appartenevano al disegno precedente',
  'change.undoneFigure': '{figure} è stata chiusa: Annulla è tornato al disegno precedente (Ripeti la riapre)',
  'change.figureAgain': '{figure} è di nuovo aperta',
  'change.otherFamily': '{figure} è stata chiusa: mostra lo schema {scheme}',
  'change.sameDesign': 'Aperto {source}: è il disegno già mostrato',
  'change.theLink': 'il link',
  'change.beforeLink': 'Prima del link',
  'change.kept': "Aperto {opened}. Il disegno sostituito è conservato in Disegni salvati → '{name}'; anche Annulla lo riporta indietro.",
  'change.notKept': 'Aperto {opened}. Il disegno sostituito non ha potuto essere conservato in Disegni salvati ({error}); Annulla lo riporta indietro finché questa scheda resta aperta.',
  'change.sweepNone': 'la variazione di {param} si è fermata: uno schema {scheme} non ha {param}',
  'change.sweepTwins': 'la variazione di {param} prosegue con {param} = {values}, le stesse maschere di {from} = {before} di prima',
  'change.sweepDefault': 'la variazione di {param} ora percorre {param} = {values}: {from} = {before} è fuori dall’intervallo di questo schema',
  'change.levelCapped': 'il livello {wanted} disegnerebbe {count} punti; disegno il livello {cap}',
  'change.pin': 'Fissata {pin}: {label}',
} satisfies Messages;
