import type { Messages } from '../catalog';

export default {
  'figure.label': '{paper} Fig. {number}',

  'schemes.note.fourpointW': 'C¹ démontrée pour 0 < w < (√5 − 1)/8 (Dyn–Gregory–Levin), jusqu’à 0,1927 (Hechler–Mößner–Reif)',
  'schemes.hint.customM': 'la dilatation du masque personnalisé',
  'schemes.hint.customA': 'les coefficients, par exemple a=-1/16,0,9/16,1,9/16,0,-1/16',
  'schemes.hint.fourpointW': 'la tension du schéma à quatre points',
  'schemes.formula.custom': { one: 'masque personnalisé, {count} coefficient, M = {M}', other: 'masque personnalisé, {count} coefficients, M = {M}' },
  'schemes.formula.fourpoint': 'schéma à quatre points de Dyn–Levin–Gregory (1987)',

  'teach.bbasis.chartName': '{scheme} sur {interval}',

  'refuse.tab.notTab': '« {key} » n’est pas la sauvegarde automatique d’un onglet',
  'refuse.json.at': 'il s’interrompt à la ligne {line}, colonne {column}',
  'refuse.json.ends': 'il se termine trop tôt',
  'refuse.json.token': '« {token} » inattendu',
  'refuse.lesson.notJsonBare': 'le fichier n’est pas du JSON',
  'refuse.core.atLevel': '{name} au niveau {level}',
  'refuse.core.toLevel': '{name} jusqu’au niveau {level}',
  'refuse.core.on': '{what} sur [{a} ; {b}]',
  'errors.svg.transform': 'la transformation « {text} » est illisible',

  'refuse.expr.empty': 'saisissez une expression en x, par exemple abs(x)',
  'refuse.expr.column': '{problem} à la colonne {column}',
  'refuse.expr.nesting': 'l’expression s’imbrique sur plus de {max} niveaux',
  'refuse.expr.chained': 'les comparaisons ne s’enchaînent pas ; utilisez if() ou des parenthèses avant « {token} »',
  'refuse.expr.endsEarly': 'l’expression se termine trop tôt : un nombre, x ou une fonction est attendu',
  'refuse.expr.unexpected': '« {token} » inattendu',
  'refuse.expr.unknownFunction': 'fonction inconnue « {name} »',
  'refuse.expr.unknownName': 'nom inconnu « {name} »',
  'refuse.expr.openAfter': '« ( » attendue après la fonction « {name} »',
  'refuse.expr.arguments': { one: '« {name} » prend {count} argument, reçu {got}', other: '« {name} » prend {count} arguments, reçu {got}' },
  'refuse.expr.argumentsRange': '« {name} » prend de {min} à {max} arguments, reçu {got}',
  'refuse.expr.missingClose': 'il manque la « ) » de la « ( » de la colonne {column}',
  'refuse.expr.expectedClose': '« ) » attendue, mais « {token} » trouvé',
  'refuse.expr.tooLong': 'l’expression dépasse {max} caractères ({length})',
  'refuse.expr.character': 'caractère inattendu « {token} »',
  'refuse.expr.digitAround': 'un chiffre est attendu avant ou après « . »',
  'refuse.expr.numberAfter': 'un nombre est attendu après « {token} »',
} satisfies Messages;
