import { createHash } from 'node:crypto';
import { readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, relative, resolve, sep } from 'node:path';
import type { Plugin } from 'vite';

const SOURCE = new URL('../src/offline/serviceWorker.js', import.meta.url);
const VERSION_SLOT = "'__RIPPLET_VERSION__'";
const PRECACHE_SLOT = "const PRECACHE = ['./'];";

/** Every file under dir, as paths relative to it with '/' separators, sorted. */
function filesUnder(dir: string): string[] {
  const found: string[] = [];
  const walk = (at: string): void => {
    for (const entry of readdirSync(at, { withFileTypes: true })) {
      const path = join(at, entry.name);
      if (entry.isDirectory()) walk(path);
      else found.push(relative(dir, path).split(sep).join('/'));
    }
  };
  walk(dir);
  return found.sort();
}

/**
 * Files the app never loads: the host's own configuration (`_headers`, which Cloudflare Pages does not serve, and
 * which GitHub Pages drops without `.nojekyll`), dotfiles, source maps, and what only other programs read: the
 * manifest's screenshots and the link preview's image.
 * One missing file would fail the whole install, and the app would never work offline there.
 */
export function isPrecached(file: string): boolean {
  const name = file.split('/').pop()!;
  const forOthers = file.startsWith('screenshots/') || file === 'og-image.png';
  return file !== 'sw.js' && !forOthers && !name.startsWith('_') && !name.startsWith('.') && !file.endsWith('.map');
}

/** The service worker's source for the built files in outDir: their list, and a version that changes with any of them. */
export function serviceWorkerSource(outDir: string, template: string): string {
  const files = filesUnder(outDir).filter(isPrecached);
  const hash = createHash('sha256');
  for (const file of files) hash.update(file).update('\0').update(readFileSync(join(outDir, file)));
  const precache = ['./', ...files.map((file) => `./${file}`)];
  if (!template.includes(VERSION_SLOT) || !template.includes(PRECACHE_SLOT)) {
    throw new Error('src/offline/serviceWorker.js lost its VERSION or PRECACHE line: the build cannot fill them in');
  }
  return template
    .replace(VERSION_SLOT, JSON.stringify(hash.digest('hex').slice(0, 16)))
    .replace(PRECACHE_SLOT, `const PRECACHE = ${JSON.stringify(precache)};`);
}

/** After the build is written (public/ included), writes dist/sw.js listing every file of it. */
export function serviceWorker(): Plugin {
  let outDir = 'dist';
  return {
    name: 'ripplet:service-worker',
    apply: 'build',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
    },
    closeBundle() {
      writeFileSync(join(outDir, 'sw.js'), serviceWorkerSource(outDir, readFileSync(SOURCE, 'utf8')));
    },
  };
}
