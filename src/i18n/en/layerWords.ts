/**
 * Words that src/state, src/schemes and the core's refusals put on screen (issue 26's leftovers): figure names, the
 * sliders' notes, a link's missing keys, the formula's name, damaged entries, SVG transforms and f(x)'s errors.
 */
export default {
  'figure.label': '{paper} Fig. {number}',

  'schemes.note.fourpointW': 'C¹ proven for 0 < w < (√5 − 1)/8 (Dyn–Gregory–Levin), to 0.1927 (Hechler–Mößner–Reif)',
  'schemes.hint.customM': 'the dilation of the custom mask',
  'schemes.hint.customA': 'the coefficients, e.g. a=-1/16,0,9/16,1,9/16,0,-1/16',
  'schemes.hint.fourpointW': 'the tension of the four-point scheme',
  'schemes.formula.custom': { one: 'custom mask, {count} coefficient, M = {M}', other: 'custom mask, {count} coefficients, M = {M}' },
  'schemes.formula.fourpoint': 'Dyn–Levin–Gregory four-point scheme (1987)',

  'teach.preset.paper10': '(10): (−3.5 − x)(−3.5 + x) on [−3.5, 3.5]',
  'teach.preset.abs': '|x|',
  'teach.preset.step': 'step (Heaviside)',
  'teach.preset.sin': 'sin x',
  'teach.preset.ramp': 'monotone ramp',
  'teach.bbasis.chartName': '{scheme} on {interval}',

  'refuse.tab.notTab': "'{key}' is not a tab's autosave",
  'refuse.json.at': 'it breaks off at line {line}, column {column}',
  'refuse.json.ends': 'it ends too early',
  'refuse.json.token': "unexpected '{token}'",
  'refuse.lesson.notJsonBare': 'the file is not JSON',
  'refuse.core.atLevel': '{name} at level {level}',
  'refuse.core.toLevel': '{name} to level {level}',
  'refuse.core.on': '{what} on [{a}, {b}]',
  'errors.svg.transform': 'the transform "{text}" cannot be read',

  'refuse.expr.empty': 'enter an expression in x, for example abs(x)',
  'refuse.expr.column': '{problem} at column {column}',
  'refuse.expr.nesting': 'the expression nests deeper than {max} levels',
  'refuse.expr.chained': "comparisons cannot be chained; use if() or parentheses before '{token}'",
  'refuse.expr.endsEarly': 'the expression ends too early: expected a number, x or a function',
  'refuse.expr.unexpected': "unexpected '{token}'",
  'refuse.expr.unknownFunction': "unknown function '{name}'",
  'refuse.expr.unknownName': "unknown name '{name}'",
  'refuse.expr.openAfter': "expected '(' after the function '{name}'",
  'refuse.expr.arguments': { one: "'{name}' takes {count} argument, got {got}", other: "'{name}' takes {count} arguments, got {got}" },
  'refuse.expr.argumentsRange': "'{name}' takes {min} to {max} arguments, got {got}",
  'refuse.expr.missingClose': "missing ')' for the '(' at column {column}",
  'refuse.expr.expectedClose': "expected ')' but found '{token}'",
  'refuse.expr.tooLong': 'the expression is longer than {max} characters ({length})',
  'refuse.expr.character': "unexpected character '{token}'",
  'refuse.expr.digitAround': "expected a digit before or after '.'",
  'refuse.expr.numberAfter': "expected a number after '{token}'",
} as const;
