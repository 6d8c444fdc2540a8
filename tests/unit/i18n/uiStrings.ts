import fs from 'node:fs';
import path from 'node:path';
import ts from 'typescript';

/** A string literal of the source that reads like words shown to a person, with where it is. */
export interface Finding {
  readonly file: string;
  readonly line: number;
  readonly text: string;
}

/** Values of KeyboardEvent.key and DataTransfer types the code compares with: never shown. */
const KEY_NAMES = new Set(['Escape', 'Enter', 'ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'PageUp', 'PageDown', 'Home', 'End', 'Delete', 'Backspace', 'Insert', 'Tab', 'Files', 'Shift', 'Control', 'Alt', 'Meta']);
/** Names that are the same in every language: the app, the papers' authors and scheme families, file formats. */
const NAMES = /^(Ripplet|Pitolli|Pitolli \(\d+\)|B-spline|GPP \(m, h(, l)?\)|WebM|SVG|PNG|CSV|JSON|MediaRecorder|Ctrl|Shift|Alt|Esc|Tab|Enter|Home|End|PgUp|PgDn|Insert|Delete|Backspace)$/;
// Functions whose string arguments are catalog keys or are never shown.
const NOT_SHOWN_CALLS = new Set(['t', 'localText', 'querySelector', 'querySelectorAll', 'closest', 'matches', 'createElement', 'createElementNS', 'addEventListener', 'removeEventListener', 'getPropertyValue', 'setProperty', 'import', 'postMessage', 'getItem', 'setItem', 'removeItem', 'getData', 'setData', 'includes']);

/** Small words of English prose that a class list or a CSS value never holds. */
const PROSE = /\b(the|a|an|of|to|is|was|were|and|or|not|no|in|on|at|for|with|it|its|this|be|has|can|could|from|by)\b/;

/**
 * Whether a literal's text looks like words rather than code: two words, or a capitalised word. A template's text
 * has its ${…} gaps; a name alone (Ripplet, a key's name) is exempt only as a whole literal.
 */
export function looksLikeWords(text: string, template = false): boolean {
  const bare = text.trim();
  if (bare === '' || (!template && (KEY_NAMES.has(bare) || NAMES.test(bare)))) return false;
  // Markup, CSS, SVG attribute values and class lists are code.
  if (/^</.test(bare) || /xmlns|minmax\(|:not\(|:scope|^[.#[]|^x(Min|Mid|Max)Y/.test(bare)) return false;
  if (/^[a-z0-9_ -]+$/.test(bare) && !PROSE.test(bare)) return false;
  return /\p{L}{2,}[ \u00a0]+\p{L}{2,}/u.test(bare) || /^\p{Lu}\p{Ll}{2,}/u.test(bare);
}

function calleeName(call: ts.CallExpression | ts.NewExpression): string {
  const callee = call.expression;
  if (ts.isIdentifier(callee)) return callee.text;
  if (ts.isPropertyAccessExpression(callee)) return callee.name.text;
  return call.kind === ts.SyntaxKind.CallExpression && callee.kind === ts.SyntaxKind.ImportKeyword ? 'import' : '';
}

/** Whether a literal sits where nothing shown comes from: a key for t(), an import, a thrown error, a type. */
function notShown(node: ts.Node): boolean {
  for (let at: ts.Node = node, parent = node.parent; parent !== undefined; at = parent, parent = parent.parent) {
    if (ts.isImportDeclaration(parent) || ts.isExportDeclaration(parent) || ts.isLiteralTypeNode(parent) || ts.isTypeNode(parent)) return true;
    if (ts.isThrowStatement(parent)) return true;
    if ((ts.isCallExpression(parent) || ts.isNewExpression(parent)) && parent.arguments?.includes(at as ts.Expression)) {
      if (NOT_SHOWN_CALLS.has(calleeName(parent))) return true;
      if (ts.isNewExpression(parent) && /Error$/.test(calleeName(parent))) return true;
      return false;
    }
    // Comparisons (event.key === 'Escape', kind === 'Polygon') and property keys are code.
    if (ts.isBinaryExpression(parent) && [ts.SyntaxKind.EqualsEqualsEqualsToken, ts.SyntaxKind.ExclamationEqualsEqualsToken].includes(parent.operatorToken.kind)) return true;
    if (ts.isPropertyAssignment(parent) && parent.name === at) return true;
    if (ts.isCaseClause(parent) && parent.expression === at) return true;
    if (ts.isElementAccessExpression(parent) && parent.argumentExpression === at) return true;
    if (ts.isStatement(parent)) return false;
  }
  return false;
}

function literalText(node: ts.Node): { readonly text: string; readonly template: boolean } | null {
  if (ts.isStringLiteral(node) || ts.isNoSubstitutionTemplateLiteral(node)) return { text: node.text, template: false };
  // A template's own words, with each ${…} as a gap.
  if (ts.isTemplateExpression(node)) return { text: [node.head.text, ...node.templateSpans.map((span) => span.literal.text)].join(' '), template: true };
  return null;
}

/** Every literal of `source` that reads like words and is not in a place where nothing shown comes from. */
export function findWords(file: string, source: string): Finding[] {
  const tree = ts.createSourceFile(file, source, ts.ScriptTarget.Latest, true);
  const found: Finding[] = [];
  const visit = (node: ts.Node): void => {
    const literal = literalText(node);
    if (literal !== null) {
      const { text, template } = literal;
      if (looksLikeWords(text, template) && !notShown(node)) found.push({ file, line: tree.getLineAndCharacterOfPosition(node.getStart()).line + 1, text });
      if (!ts.isTemplateExpression(node)) return;
    }
    ts.forEachChild(node, visit);
  };
  visit(tree);
  return found;
}

/** The .ts files under a folder. */
export function sourceFiles(root: string): string[] {
  return fs.readdirSync(root, { withFileTypes: true }).flatMap((entry) => {
    const full = path.join(root, entry.name);
    if (entry.isDirectory()) return sourceFiles(full);
    return entry.name.endsWith('.ts') ? [full] : [];
  });
}
