import type { Messages } from '../catalog';

export default {
  'figure.label': '{paper} Fig. {number}',

  'schemes.note.fourpointW': 'C¹ demostrada para 0 < w < (√5 − 1)/8 (Dyn–Gregory–Levin), hasta 0,1927 (Hechler–Mößner–Reif)',
  'schemes.hint.customM': 'la dilatación de la máscara personalizada',
  'schemes.hint.customA': 'los coeficientes, por ejemplo a=-1/16,0,9/16,1,9/16,0,-1/16',
  'schemes.hint.fourpointW': 'la tensión del esquema de cuatro puntos',
  'schemes.formula.custom': { one: 'máscara personalizada, {count} coeficiente, M = {M}', other: 'máscara personalizada, {count} coeficientes, M = {M}' },
  'schemes.formula.fourpoint': 'esquema de cuatro puntos de Dyn–Levin–Gregory (1987)',

  'teach.bbasis.chartName': '{scheme} en {interval}',

  'refuse.tab.notTab': '«{key}» no es el guardado automático de una pestaña',
  'refuse.json.at': 'se interrumpe en la línea {line}, columna {column}',
  'refuse.json.ends': 'termina demasiado pronto',
  'refuse.json.token': '«{token}» inesperado',
  'refuse.lesson.notJsonBare': 'el archivo no es JSON',
  'refuse.core.atLevel': '{name} en el nivel {level}',
  'refuse.core.toLevel': '{name} hasta el nivel {level}',
  'refuse.core.on': '{what} en [{a}; {b}]',
  'errors.svg.transform': 'la transformación «{text}» no se puede leer',

  'refuse.expr.empty': 'escribe una expresión en x, por ejemplo abs(x)',
  'refuse.expr.column': '{problem} en la columna {column}',
  'refuse.expr.nesting': 'la expresión se anida en más de {max} niveles',
  'refuse.expr.chained': 'las comparaciones no se pueden encadenar; usa if() o paréntesis antes de «{token}»',
  'refuse.expr.endsEarly': 'la expresión termina demasiado pronto: se esperaba un número, x o una función',
  'refuse.expr.unexpected': '«{token}» inesperado',
  'refuse.expr.unknownFunction': 'función desconocida «{name}»',
  'refuse.expr.unknownName': 'nombre desconocido «{name}»',
  'refuse.expr.openAfter': 'se esperaba «(» después de la función «{name}»',
  'refuse.expr.arguments': { one: '«{name}» admite {count} argumento, recibió {got}', other: '«{name}» admite {count} argumentos, recibió {got}' },
  'refuse.expr.argumentsRange': '«{name}» admite de {min} a {max} argumentos, recibió {got}',
  'refuse.expr.missingClose': 'falta el «)» del «(» de la columna {column}',
  'refuse.expr.expectedClose': 'se esperaba «)» pero hay «{token}»',
  'refuse.expr.tooLong': 'la expresión tiene más de {max} caracteres ({length})',
  'refuse.expr.character': 'carácter inesperado «{token}»',
  'refuse.expr.digitAround': 'se esperaba una cifra antes o después de «.»',
  'refuse.expr.numberAfter': 'se esperaba un número después de «{token}»',
} satisfies Messages;
