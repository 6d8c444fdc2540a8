import { mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';

export interface BundleRow {
  readonly file: string;
  readonly role: 'initial' | 'worker';
  readonly bytes: number;
  readonly gzipBytes: number;
}

const gzipSize = (file: string) => gzipSync(readFileSync(file), { level: 9 }).length;

/** The JavaScript that dist/index.html loads (its module scripts and their static imports), and the worker chunks, gzipped. */
export function bundleBench(dist = 'dist'): BundleRow[] {
  const html = readFileSync(join(dist, 'index.html'), 'utf8');
  const initial = new Set<string>();
  const pending = [...html.matchAll(/<(?:script|link)\b[^>]*(?:src|href)="\.?\/?([^"]+\.js)"/g)].map((m) => m[1]!);
  while (pending.length > 0) {
    const file = pending.pop()!;
    if (initial.has(file)) continue;
    initial.add(file);
    const code = readFileSync(join(dist, file), 'utf8');
    // Static imports between chunks: import … from "./x.js" (dynamic import() chunks are not initial).
    for (const m of code.matchAll(/(?:^|[;}\s])import(?:[^'"()]*?from)?\s*["']\.\/([^"']+\.js)["']/g)) pending.push(join(file, '..', m[1]!));
  }
  const assets = readdirSync(join(dist, 'assets')).filter((f) => f.endsWith('.js')).map((f) => `assets/${f}`);
  return assets
    .filter((file) => initial.has(file) || /worker/i.test(file))
    .map((file) => {
      const path = join(dist, file);
      return { file, role: initial.has(file) ? 'initial' : 'worker', bytes: readFileSync(path).length, gzipBytes: gzipSize(path) } as const;
    });
}

export interface LibraryRow {
  /** What a program imports from the package. */
  readonly entry: string;
  readonly gzipBytes: number;
}

/**
 * What a bundler keeps of the package for one import (Vite, minified, gzip level 9): limitPoints alone (no end
 * interpolation), bsplineMask alone, and curvePoints with its ends (tests/package/treeShake.test.mjs holds the bounds).
 */
export async function libraryBench(names: readonly string[] = ['limitPoints', 'bsplineMask', 'curvePoints']): Promise<LibraryRow[]> {
  const { build } = await import('vite');
  const folder = mkdtempSync(join(tmpdir(), 'ripplet-bench-'));
  try {
    const rows: LibraryRow[] = [];
    for (const name of names) {
      const entry = join(folder, `${name}.js`);
      writeFileSync(entry, `export { ${name} } from ${JSON.stringify(resolve('src/core/index.ts'))};\n`);
      const output = await build({ configFile: false, logLevel: 'silent', root: folder, build: { write: false, minify: true, target: 'es2022', lib: { entry, formats: ['es'], fileName: name } } });
      const result = Array.isArray(output) ? output[0]! : output;
      if (!('output' in result)) throw new Error('libraryBench: no bundle');
      const chunk = result.output.find((file) => file.type === 'chunk')!;
      rows.push({ entry: name, gzipBytes: gzipSync(chunk.code, { level: 9 }).length });
    }
    return rows;
  } finally {
    rmSync(folder, { recursive: true, force: true });
  }
}
