// npm run build:lib: src/core as ES modules with type declarations in lib/, the package's contents, and
// <ripplet-editor> (src/element.ts) bundled by Vite into lib/element/ for ripplet/element, with its declarations.
// tsc emits one file per module; Node needs the extensions that the sources leave out, so they are added.
import { spawnSync } from 'node:child_process';
import { copyFileSync, existsSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const lib = join(root, 'lib');
rmSync(lib, { recursive: true, force: true });
const tsc = spawnSync(process.execPath, [join(root, 'node_modules/typescript/bin/tsc'), '-p', join(root, 'tsconfig.lib.json')], { stdio: 'inherit' });
if (tsc.status !== 0) process.exit(tsc.status ?? 1);

/** './x' → './x.js', './dir' → './dir/index.js', for every relative specifier of a module in `file`. */
function withExtensions(file, text) {
  const from = dirname(file);
  return text.replace(/(\bfrom\s+|\bimport\s*\(\s*|\bimport\s+)(['"])(\.\.?\/[^'"]*)\2/g, (whole, keyword, quote, spec) => {
    if (/\.(js|json)$/.test(spec)) return whole;
    const target = resolve(from, spec);
    if (existsSync(`${target}.js`)) return `${keyword}${quote}${spec}.js${quote}`;
    if (existsSync(join(target, 'index.js'))) return `${keyword}${quote}${spec}/index.js${quote}`;
    throw new Error(`build:lib: cannot resolve ${spec} from ${file}`);
  });
}

function walk(dir) {
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) walk(path);
    else if (/\.(js|d\.ts)$/.test(name)) writeFileSync(path, withExtensions(path, readFileSync(path, 'utf8')));
  }
}
walk(lib);

// The element is the app's views, state and worker: one module of its own (d3 and the styles inside it, the
// worker a file beside it), so that the package still installs no dependency.
const { build } = await import('vite');
const elementDir = join(lib, 'element');
await build({
  configFile: false,
  root,
  logLevel: 'warn',
  base: './',
  worker: { format: 'es' },
  build: {
    target: 'es2022',
    outDir: elementDir,
    emptyOutDir: true,
    copyPublicDir: false,
    sourcemap: false,
    lib: { entry: join(root, 'src/element.ts'), formats: ['es'], fileName: () => 'element.js' },
  },
});
// src/ui/element/api.ts holds types only: it is its own declaration file.
copyFileSync(join(root, 'src/ui/element/api.ts'), join(elementDir, 'api.d.ts'));
writeFileSync(join(elementDir, 'element.d.ts'), `import type { RippletEditorElement } from './api.js';
export type { RippletEditorElement, RippletEditorEventMap, RippletState } from './api.js';
/** <ripplet-editor>'s class: importing ripplet/element defines the element under that name. */
export declare const RippletEditor: { new (): RippletEditorElement; readonly prototype: RippletEditorElement; readonly observedAttributes: readonly string[] };
/** Defines <ripplet-editor> once (under another name if given); a second call does nothing. */
export declare function defineRippletEditor(name?: string): void;
`);
console.error('build:lib: wrote lib/ (ES modules and .d.ts of src/core, and lib/element/)');
