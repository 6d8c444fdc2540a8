import type { Messages } from '../catalog';

export default {
  'figure.label': '{paper} Fig. {number}',

  'schemes.note.fourpointW': 'C¹ dimostrata per 0 < w < (√5 − 1)/8 (Dyn–Gregory–Levin), fino a 0,1927 (Hechler–Mößner–Reif)',
  'schemes.hint.customM': 'la dilatazione della maschera personalizzata',
  'schemes.hint.customA': 'i coefficienti, per esempio a=-1/16,0,9/16,1,9/16,0,-1/16',
  'schemes.hint.fourpointW': 'la tensione dello schema a quattro punti',
  'schemes.formula.custom': { one: 'maschera personalizzata, {count} coefficiente, M = {M}', other: 'maschera personalizzata, {count} coefficienti, M = {M}' },
  'schemes.formula.fourpoint': 'schema a quattro punti di Dyn–Levin–Gregory (1987)',

  'teach.bbasis.chartName': '{scheme} su {interval}',

  'refuse.tab.notTab': '‘{key}’ non è il salvataggio automatico di una scheda',
  'refuse.json.at': 'si interrompe alla riga {line}, colonna {column}',
  'refuse.json.ends': 'finisce troppo presto',
  'refuse.json.token': '‘{token}’ inatteso',
  'refuse.lesson.notJsonBare': 'il file non è JSON',
  'refuse.core.atLevel': '{name} al livello {level}',
  'refuse.core.toLevel': '{name} fino al livello {level}',
  'refuse.core.on': '{what} su [{a}; {b}]',
  'errors.svg.transform': 'la trasformazione “{text}” non si può leggere',

  'refuse.expr.empty': 'scrivi un’espressione in x, per esempio abs(x)',
  'refuse.expr.column': '{problem} alla colonna {column}',
  'refuse.expr.nesting': 'l’espressione è annidata su più di {max} livelli',
  'refuse.expr.chained': 'i confronti non si possono concatenare; usa if() o le parentesi prima di ‘{token}’',
  'refuse.expr.endsEarly': 'l’espressione finisce troppo presto: ci vuole un numero, x o una funzione',
  'refuse.expr.unexpected': '‘{token}’ inatteso',
  'refuse.expr.unknownFunction': 'funzione sconosciuta ‘{name}’',
  'refuse.expr.unknownName': 'nome sconosciuto ‘{name}’',
  'refuse.expr.openAfter': 'ci vuole ‘(’ dopo la funzione ‘{name}’',
  'refuse.expr.arguments': { one: '‘{name}’ vuole {count} argomento, ne ha {got}', other: '‘{name}’ vuole {count} argomenti, ne ha {got}' },
  'refuse.expr.argumentsRange': '‘{name}’ vuole da {min} a {max} argomenti, ne ha {got}',
  'refuse.expr.missingClose': 'manca la ‘)’ della ‘(’ alla colonna {column}',
  'refuse.expr.expectedClose': 'ci vuole ‘)’ ma c’è ‘{token}’',
  'refuse.expr.tooLong': 'l’espressione supera i {max} caratteri ({length})',
  'refuse.expr.character': 'carattere inatteso ‘{token}’',
  'refuse.expr.digitAround': 'ci vuole una cifra prima o dopo ‘.’',
  'refuse.expr.numberAfter': 'ci vuole un numero dopo ‘{token}’',
} satisfies Messages;
