import { readdirSync, readFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';

const root = join(__dirname, '../../..');
const BUDGETS = 'src/core/budgets.ts';
const DECLARATION = /\bconst (MAX_[A-Z0-9_]+) =/g;

/**
 * The MAX_ constants allowed outside core/budgets, each with why: they shape a drawing or a text rather than bound
 * work, or they sit in a module that may not import core/budgets.
 */
const ALLOWED: Record<string, string> = {
  'src/ui/inputOrigin.ts MAX_GAP_MS': 'how far back an event still counts as the source of the next: a window, not a cap',
  'src/ui/properties/factorisation.ts MAX_TERMS': 'how many terms of q are written out before an ellipsis: typography',
  'src/ui/properties/rootsScale.ts MAX_EXTENT': 'the widest of the plot half-widths EXTENTS beside it: layout',
  'src/ui/charts/maskChart.ts MAX_ROOM_SHARE': 'share of the plot height upright labels may take: layout',
  'src/ui/charts/chartText.ts MAX_NAMED': 'how many maxima a caption names before it counts them: wording',
  'src/text/fraction.ts MAX_DENOMINATOR': 'text is a leaf that imports nothing (eslint), and this is how a number is written',
  'src/core/internal/eigen.ts MAX_SIZE': "core/internal is core's floor and may not import core/budgets (eslint)",
  'src/core/internal/roots.ts MAX_ROOT_DEGREE': "core/internal is core's floor and may not import core/budgets (eslint)",
  'src/core/internal/roots.ts MAX_SWEEPS': "an iteration cap of Aberth's method, inside core's floor",
  'src/core/internal/spectralRadius.ts MAX_ITERATIONS': "an iteration cap of the power method, inside core's floor",
  'src/core/internal/jointSpectralRadius.ts MAX_WORDS': "a search cap of the joint spectral radius, inside core's floor",
};

function sources(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) return sources(path);
    return entry.name.endsWith('.ts') ? [relative(root, path).split('\\').join('/')] : [];
  });
}

/** Every `const MAX_… =` declared in src outside core/budgets, as "path NAME". */
function strayLimits(files: readonly string[], read: (file: string) => string): string[] {
  return files
    .filter((file) => file !== BUDGETS)
    .flatMap((file) => [...read(file).matchAll(DECLARATION)].map((match) => `${file} ${match[1]}`));
}

describe('core/budgets holds every limit', () => {
  const files = sources(join(root, 'src'));
  const read = (file: string): string => readFileSync(join(root, file), 'utf8');
  const found = strayLimits(files, read);

  it('finds no MAX_ constant outside core/budgets but the allowed display constants', () => {
    expect(found.filter((entry) => !(entry in ALLOWED))).toEqual([]);
  });

  it('allows only constants that still exist, each with a reason', () => {
    for (const [entry, reason] of Object.entries(ALLOWED)) {
      expect(found, entry).toContain(entry);
      expect(reason.length).toBeGreaterThan(10);
    }
  });

  it('catches a limit declared elsewhere, exported or not', () => {
    const planted: Record<string, string> = {
      'src/state/x.ts': 'export const MAX_THINGS = 3;\n',
      'src/ui/y.ts': 'function f() {\n  const MAX_2D_ROWS = 4;\n}\n',
      [BUDGETS]: 'export const MAX_FINE = 1;\n',
    };
    expect(strayLimits(Object.keys(planted), (file) => planted[file]!)).toEqual(['src/state/x.ts MAX_THINGS', 'src/ui/y.ts MAX_2D_ROWS']);
  });

  it('keeps core/budgets a leaf that imports nothing', () => {
    expect(read(BUDGETS)).not.toMatch(/^\s*import\b|\bfrom ['"]/m);
  });
});
