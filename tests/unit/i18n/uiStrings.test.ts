import fs from 'node:fs';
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
