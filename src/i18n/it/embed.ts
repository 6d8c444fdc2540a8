import type { Messages } from '../catalog';

export default {
  'embedApi.pointsShape': 'points deve essere [[x, y], …] o "x,y;x,y;…"',
  'embedApi.pointNumbers': 'points: il punto {index} deve essere [x, y] con numeri finiti',
  'embedApi.designObject': 'il disegno deve essere un oggetto come { "h": 0.25 }',
  'embedApi.unknownKey': 'chiave sconosciuta {key} (attese {keys})',
  'embedApi.figureId': 'figure deve essere l’id di una figura come pitolli-4, oppure null',
  'embedApi.notAParameter': '{key} non è un parametro dello schema {family} (i suoi parametri: {keys})',
  'embedApi.number': '{key} deve essere un numero, ricevuto {value}',
  'embedApi.closed': 'closed deve essere true o false, ricevuto {value}',
  'embedApi.textOrNumber': '{key} deve essere un testo o un numero',
  'embedApi.originEncoding': 'origin: codifica percentuale malformata in {text}',
  'embedApi.originEmpty': 'origin è vuoto (atteso un’origine come https://course.example)',
  'embedApi.originCount': 'origin indica {count} origini; al massimo {max}',
  'embedApi.originShape': 'origin deve contenere origini come https://course.example (protocollo, host e porta, senza percorso), ricevuto {text}',
  'embedApi.version': 'la versione {version} non è supportata qui (questo editor incorporato usa la versione {spoken})',
  'embedApi.unknownType': 'tipo di messaggio sconosciuto {type} (atteso ripplet:get o ripplet:set)',
  'embedApi.foreignOrigin': 'i messaggi da {origin} non sono accettati: il link di questo editor incorporato consente solo {allowed}',
} satisfies Messages;
