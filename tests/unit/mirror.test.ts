import { existsSync, readdirSync } from 'node:fs';
import { join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';

// The unit test tree mirrors src/: tests/unit/A/B.test.ts tests the module src/A/B.ts (or src/A/B/index.ts), so
// that a module's tests are found at its own path. tests/unit/scripts/ mirrors scripts/, tests/unit/e2e/ the e2e
// helpers of tests/e2e/. Tests of several modules together, property tests across the API, and checks of files
// that are no module stand in UNMIRRORED, each with why.
const UNMIRRORED: Readonly<Record<string, string>> = {
  'state/italianErrors.test.ts': "state's refusals across its readers (CSV, JSON files, saved designs, recovery, lesson links, GPP notices) said in Italian",
  'core/badInput.test.ts': "core's public API as a whole: every entry point refuses bad input with a RangeError naming it",
  'core/validation.test.ts': "core's public API as a whole: the messages of every entry point's checks",
  'core/validationProperties.test.ts': "property tests of core's checks across its entry points",
  'core/expressionProperties.test.ts': 'property tests of the expression language (parse, evaluate, print) together',
  'core/masks.test.ts': "every family's mask constructor against the papers' closed forms",
  'core/shapeVariation.test.ts': 'property tests: the limit curves (limitCurve, openCurveEPI) against the shape measures (core/shape)',
  'core/bezier/curveToBezierRegistry.test.ts': "curveToBezier's property tests on every registry family, split from curveToBezier.test.ts to run beside it",
  'core/bezier/curveToBezierMasks.test.ts': "curveToBezier's property tests on fixed masks, split from curveToBezier.test.ts to run beside it",
  'core/bbasisBSpline.test.ts': "the B-basis (bbasis.ts) of B-spline masks against its closed form (masks/bspline, blendingCurve's blocks)",
  'i18n/uiStrings.test.ts': "scans src/ui, src/state, src/worker and src/schemes for words that bypass the catalog: a check of the source tree, not of one module",
  'scripts/deployRecipes.test.ts': 'checks the deploy recipes (netlify.toml, package.json scripts), not a module',
  'scripts/pageHeaders.test.ts': 'checks the headers files (public/_headers, index.html) against each other, not a module',
  'state/customMask.test.ts': 'a custom mask through state: coefficients, drag, presets, JSON and the link together',
  'state/fuzz.test.ts': 'property tests: random designs through the reducer, JSON and the link',
  'state/interpolatedEnds.test.ts': 'interpolated ends across the families, through params and core',
  'state/viewKeys.test.ts': 'the view keys of the link through the reducer, link and opening together',
  'ui/exportCurve/formats.test.ts': 'every export format (curve file, SVG document, conversions) on one curve',
  'ui/palette.test.ts': 'checks the colours of src/ui/styles/variables.css for contrast: a stylesheet, not a module',
  'worker/jobsAnalysis.test.ts': "the analysis jobs (bbasis, operator) through the job registry, on the teaching presets",
  'mirror.test.ts': 'this check itself',
};

const SOURCE_ROOTS: readonly [string, string][] = [
  ['scripts/', 'scripts/'],
  ['e2e/', 'tests/e2e/'],
  ['', 'src/'],
];

function testFiles(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const path = join(dir, entry.name);
    return entry.isDirectory() ? testFiles(path) : entry.name.endsWith('.test.ts') ? [path] : [];
  });
}

/** The source paths a test at `path` (relative to tests/unit) may mirror. */
function counterparts(path: string): string[] {
  const [prefix, root] = SOURCE_ROOTS.find(([from]) => path.startsWith(from))!;
  const base = root + path.slice(prefix.length, -'.test.ts'.length);
  return ['.ts', '.mjs', '.js', '/index.ts'].map((ending) => base + ending);
}

describe('the unit test tree mirrors src/', () => {
  const tests = testFiles('tests/unit').map((path) => relative('tests/unit', path).split('\\').join('/'));

  it('finds the test files (the check cannot pass by looking nowhere)', () => {
    expect(tests.length).toBeGreaterThan(100);
    expect(tests).toContain('core/limitCurve.test.ts');
  });

  it('puts every unit test at the path of the module it tests, or names it in UNMIRRORED with a reason', () => {
    const strays = tests.filter((path) => !(path in UNMIRRORED) && !counterparts(path).some((source) => existsSync(source)));
    expect(strays).toEqual([]);
  });

  it('keeps UNMIRRORED to files that exist and do lack a mirrored module', () => {
    const stale = Object.keys(UNMIRRORED).filter(
      (path) => path !== 'mirror.test.ts' && (!tests.includes(path) || counterparts(path).some((source) => existsSync(source))),
    );
    expect(stale).toEqual([]);
  });
});
