import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { findWords, looksLikeWords, sourceFiles } from './uiStrings';

/**
 * Literals of src/ui that read like words but are not shown as such, each with why. Anything else that reads like
 * words must come from the catalog (t()), so that every locale can say it.
 */
const NOT_WORDS: readonly string[] = [
  // Key caps that are words: the dialog shows them through KEY_WORDS (designer/shortcutList.ts), in the catalog.
  'Drag',
  'Double-click',
  'Wheel',
  'Pinch',
  'Hover',
  // The import worker's own size check: the page refuses such a file first, in its language (toolbar/importFile.ts).
  'the file is   bytes long; at most  ',
  // The worker cannot read the catalog; the page shows only whether its reading failed, in its own words.
  'it could not be read',
  // TikZ source written into the exported file (exportCurve/tikzCurve.ts): code, not words; its text goes through t().
  '  \\draw[line width=1.5pt, line join=round]  ',
  '  \\node[anchor=north west, font=\\small] at (0,-0.2) { };',
  '  \\node[anchor=north west, font=\\small] at (0,-0.7) { };',
  // What an unreadable autosave is called in a message that this check never shows (tabs/tabSession.ts).
  'the autosave',
];

/**
 * Literals of src/state, src/worker and src/schemes that read like words but never reach the screen as they are,
 * each with why. Anything else there that reads like words (a notice's text, an aria name, a refusal) must come
 * from the catalog.
 */
const LAYER_NOT_WORDS: readonly string[] = [
  // What a value set aside was, stored in its recovery key in English (keys must not depend on the page's
  // language); the Damaged list says it through the catalog (recovery.ts: shownName).
  'the autosave',
  'the saved designs',
  "another tab's autosave",
  "the saved design ' '",
  // The worker has no catalog: the page says these through coreErrorText (refuse.worker.failed, .notSent).
  'The computation failed:  ',
  'The result could not be sent:  ',
  // A frame's English warning, for the package and JSON; the page says its warningMessage (state/frame.ts: frameWarning).
  'No limit curve is drawn for this mask:   The φ chart shows its cascade, which does not converge.',
  'Interpolated ends are not available here ( ); drawing free ends.',
];

/**
 * Files whose English is content with translations of its own, which locales.test.ts checks: the papers' figures
 * (each locale's figure.<id>.title, .caption, .left and .right) and the built-in lessons (lesson.<id>.…, said by
 * state/course/builtin/local.ts).
 */
const CONTENT = /^src\/state\/(figures\/|compare\/figures\.ts$|course\/builtin\/)/;

const LAYERS = ['src/state', 'src/worker', 'src/schemes'];

/** What a scan of `roots` finds, as file:line: text. */
function wordsIn(roots: readonly string[], allowed: readonly string[]): string[] {
  return roots
    .flatMap((root) => sourceFiles(root))
    .filter((file) => !CONTENT.test(file.split(path.sep).join('/')))
    .flatMap((file) => findWords(file, fs.readFileSync(file, 'utf8')))
    .filter((finding) => !allowed.includes(finding.text))
    .map((f) => `${f.file}:${f.line}: ${f.text}`);
}

describe('the strings src/state, src/worker and src/schemes put on screen', () => {
  it('all come from the catalog', () => {
    expect(wordsIn(LAYERS, LAYER_NOT_WORDS)).toEqual([]);
  });

  it('the scan sees words in each place a notice, a refusal or an aria name takes them', () => {
    const source = [
      "notices = addNotice(notices, 'warning', 'The curve could not be drawn');",
      "return { ...opened, notice: { kind: 'info', text: `Opened ${name} from the link` } };",
      "dispatch({ type: 'notices/notify', kind: 'error', text: 'the file is damaged' });",
      "return readError(`fn must be off or an expression in x: ${error}`);",
      "return { ok: false, error: 'the saved designs are full' };",
      "const label = `Point ${index + 1}`;",
      "return t('change.newDefault');",
      "if (design.ends === 'interpolate') return null;",
      "throw new RangeError('the mask must hold at least 2 numbers');",
    ].join('\n');
    expect(findWords('x.ts', source).map((f) => f.text)).toEqual([
      'The curve could not be drawn',
      'Opened   from the link',
      'the file is damaged',
      'fn must be off or an expression in x:  ',
      'the saved designs are full',
      'Point  ',
    ]);
  });
});

describe('the strings src/ui shows', () => {
  it('all come from the catalog', () => {
    const found = sourceFiles('src/ui')
      .flatMap((file) => findWords(file, fs.readFileSync(file, 'utf8')))
      .filter((finding) => !NOT_WORDS.includes(finding.text));
    expect(found.map((f) => `${f.file}:${f.line}: ${f.text}`)).toEqual([]);
  });

  it('the scan sees words in each place a view puts them', () => {
    const source = [
      "node.textContent = 'Saved designs';",
      "button.setAttribute('aria-label', `Delete ${name}`);",
      "el.title = 'Back to one editor';",
      "notify('info', 'the file was read');",
      "const label = t('toolbar.undo');",
      "if (event.key === 'Escape') close();",
      "select.className = 'saved-item saved-item-damaged';",
      "throw new Error('column must be a positive width');",
    ].join('\n');
    expect(findWords('x.ts', source).map((f) => f.text)).toEqual(['Saved designs', 'Delete  ', 'Back to one editor', 'the file was read']);
    expect(looksLikeWords('Ripplet')).toBe(false);
    expect(looksLikeWords('Curve')).toBe(true);
  });
});
