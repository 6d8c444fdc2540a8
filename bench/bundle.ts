import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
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
