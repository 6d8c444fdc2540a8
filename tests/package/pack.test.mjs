// The package as others get it: `npm pack` (which builds lib/ first), installed from the tarball into an
// empty folder with no network (the core has no dependencies), then the README's example and a type check run.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { copyFileSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm';
const quiet = ['--no-audit', '--no-fund', '--loglevel=error'];

test('npm pack, then install the tarball offline in an empty folder, runs the example and type-checks against it', { timeout: 300_000 }, () => {
  const folder = mkdtempSync(join(tmpdir(), 'ripplet-pack-'));
  try {
    const report = execFileSync(npm, ['pack', '--json', '--pack-destination', folder, ...quiet], { cwd: root, encoding: 'utf8' });
    // prepack (npm run build:lib) may print before the JSON report.
    const packed = JSON.parse(report.slice(report.indexOf('[')));
    const { filename, files } = packed[0];
    const paths = files.map((f) => f.path);
    assert.ok(paths.includes('lib/index.js') && paths.includes('lib/index.d.ts'), 'the tarball holds the build and its declarations');
    assert.ok(paths.includes('examples/phi-and-curve.mjs'));
    assert.ok(paths.includes('lib/element/element.js') && paths.includes('lib/element/element.d.ts'), 'ripplet/element and its types');
    assert.ok(!paths.some((p) => p.startsWith('src/') || p.startsWith('tests/')), 'only the library, not the app or its tests');

    const app = join(folder, 'app');
    execFileSync('mkdir', ['-p', app]);
    writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'uses-ripplet', private: true, type: 'module' }));
    execFileSync(npm, ['install', '--offline', '--ignore-scripts', ...quiet, join(folder, filename)], { cwd: app, encoding: 'utf8' });
    const installed = JSON.parse(readFileSync(join(app, 'node_modules/ripplet/package.json'), 'utf8'));
    assert.deepEqual(installed.dependencies ?? {}, {}, 'the core installs nothing else');

    copyFileSync(join(root, 'examples/phi-and-curve.mjs'), join(app, 'example.mjs'));
    const output = execFileSync(process.execPath, ['example.mjs'], { cwd: app, encoding: 'utf8' });
    // φ(1) = 1/2 for this mask (h = 1/2: φ(1) = φ(2), and φ(0) = φ(3) = 0 with Σ φ(t) = 1), and Π_c's first point.
    assert.match(output, /φ\(1\.0000\) = 0\.500000/);
    assert.match(output, /support \[0, 3\], smoothness C\^1/);
    assert.match(output, /limit curve of Π_c, 15 exact points/);
    assert.match(output, /the 4-point scheme: φ is C¹/);

    // A TypeScript user: the declarations resolve under Node's own module rules.
    writeFileSync(join(app, 'check.ts'), "import { limitPoints, maskInfo, bsplineMask, type MaskInfo } from 'ripplet';\n"
      + 'const info: MaskInfo = maskInfo(bsplineMask(3, 2));\n'
      + 'const curve: Float64Array = limitPoints(new Float64Array([0, 0, 1, 0, 1, 1, 0, 1]), bsplineMask(3, 2), 2, { closed: true });\n'
      + 'export const smooth: number = info.smoothness + curve.length;\n');
    writeFileSync(join(app, 'tsconfig.json'), JSON.stringify({ compilerOptions: { module: 'nodenext', moduleResolution: 'nodenext', strict: true, noEmit: true, lib: ['ES2022'], types: [] }, include: ['check.ts'] }));
    execFileSync(process.execPath, [join(root, 'node_modules/typescript/bin/tsc'), '-p', app], { cwd: app, encoding: 'utf8' });

    // A page's script that uses <ripplet-editor>: ripplet/element's types, and the element in the DOM's own maps.
    writeFileSync(join(app, 'page.ts'), "import { defineRippletEditor, RippletEditor, type RippletEditorElement, type RippletState } from 'ripplet/element';\n"
      + "defineRippletEditor('course-editor');\n"
      + "const editor: RippletEditorElement = document.createElement('ripplet-editor');\n"
      + 'editor.h = 0.25;\n'
      + "editor.points = '0,0;1,0;1,1';\n"
      + "editor.addEventListener('change', (event) => { const state: RippletState = event.detail; console.log(state.design.scheme, state.link); });\n"
      + 'const refused: string | null = editor.set({ scheme: \'bspline\', n: 3 });\n'
      + 'export const names: readonly string[] = RippletEditor.observedAttributes;\n'
      + 'export const ok: boolean = refused === null && editor instanceof HTMLElement;\n');
    writeFileSync(join(app, 'tsconfig.page.json'), JSON.stringify({ compilerOptions: { module: 'nodenext', moduleResolution: 'nodenext', strict: true, noEmit: true, lib: ['ES2022', 'DOM'], types: [] }, include: ['page.ts'] }));
    execFileSync(process.execPath, [join(root, 'node_modules/typescript/bin/tsc'), '-p', join(app, 'tsconfig.page.json')], { cwd: app, encoding: 'utf8' });
    // The element must not type-check everything: a wrong property type is an error.
    writeFileSync(join(app, 'page.ts'), "import type { RippletEditorElement } from 'ripplet/element';\nexport const bad = (e: RippletEditorElement) => { e.closed = 'yes'; };\n");
    assert.throws(() => execFileSync(process.execPath, [join(root, 'node_modules/typescript/bin/tsc'), '-p', join(app, 'tsconfig.page.json')], { cwd: app, encoding: 'utf8', stdio: 'pipe' }), (error) => /not assignable/.test(String(error.stdout)));
  } finally {
    rmSync(folder, { recursive: true, force: true });
  }
});
