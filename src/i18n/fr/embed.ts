import type { Messages } from '../catalog';

export default {
  'embedApi.pointsShape': 'points doit être [[x, y], …] ou "x,y;x,y;…"',
  'embedApi.pointNumbers': 'points : le point {index} doit être [x, y] avec des nombres finis',
  'embedApi.designObject': 'le dessin doit être un objet tel que { "h": 0.25 }',
  'embedApi.unknownKey': 'clé inconnue {key} (attendu : {keys})',
  'embedApi.figureId': 'figure doit être un identifiant de figure tel que pitolli-4, ou null',
  'embedApi.notAParameter': '{key} n’est pas un paramètre du schéma {family} (ses paramètres : {keys})',
  'embedApi.number': '{key} doit être un nombre, reçu {value}',
  'embedApi.closed': 'closed doit être true ou false, reçu {value}',
  'embedApi.textOrNumber': '{key} doit être un texte ou un nombre',
  'embedApi.originEncoding': 'origin : encodage pourcent mal formé dans {text}',
  'embedApi.originEmpty': 'origin est vide (attendu : une origine telle que https://course.example)',
  'embedApi.originCount': 'origin nomme {count} origines ; au plus {max}',
  'embedApi.originShape': 'origin doit contenir des origines telles que https://course.example (schéma, hôte et port, sans chemin), reçu {text}',
  'embedApi.version': 'la version {version} n’est pas prise en charge ici (cette intégration parle la version {spoken})',
  'embedApi.unknownType': 'type de message inconnu {type} (attendu : ripplet:get ou ripplet:set)',
  'embedApi.foreignOrigin': 'les messages venant de {origin} ne sont pas acceptés : le lien de cette intégration n’autorise que {allowed}',
} satisfies Messages;
