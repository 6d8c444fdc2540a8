import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { serviceWorkerSource } from '../../../scripts/serviceWorkerPlugin';

const TEMPLATE = readFileSync(new URL('../../../src/offline/serviceWorker.js', import.meta.url), 'utf8');

/** A built folder with the given files (path → content). */
function built(files: Record<string, string>): string {
  const dir = mkdtempSync(join(tmpdir(), 'ripplet-sw-'));
  for (const [path, content] of Object.entries(files)) {
    mkdirSync(join(dir, path, '..'), { recursive: true });
    writeFileSync(join(dir, path), content);
  }
  return dir;
}

const precacheOf = (source: string): string[] => JSON.parse(/const PRECACHE = (\[.*\]);/.exec(source)![1]!) as string[];
const versionOf = (source: string): string => JSON.parse(/const VERSION = ("[^"]*");/.exec(source)![1]!) as string;

describe('serviceWorkerSource', () => {
  it('lists the page and every built file as relative URLs, but not sw.js itself', () => {
    const dir = built({ 'index.html': '<!doctype html>', 'assets/index-1.js': 'a', 'icons/icon.svg': '<svg/>', 'sw.js': 'old' });
    const precache = precacheOf(serviceWorkerSource(dir, TEMPLATE));
    expect(precache).toEqual(['./', './assets/index-1.js', './icons/icon.svg', './index.html']);
    expect(precache.every((url) => url.startsWith('./'))).toBe(true);
  });

  it("leaves out what the app never loads and some hosts never serve: _headers, .nojekyll, source maps", () => {
    const dir = built({ 'index.html': 'a', '_headers': '/*', '.nojekyll': '', 'assets/x.js': '1', 'assets/x.js.map': '{}', 'icons/_icon.png': 'p' });
    expect(precacheOf(serviceWorkerSource(dir, TEMPLATE))).toEqual(['./', './assets/x.js', './index.html']);
  });

  it('changes its version when any built file changes, and only then', () => {
    const one = serviceWorkerSource(built({ 'index.html': 'a', 'assets/x.js': '1' }), TEMPLATE);
    const same = serviceWorkerSource(built({ 'index.html': 'a', 'assets/x.js': '1' }), TEMPLATE);
    const changed = serviceWorkerSource(built({ 'index.html': 'a', 'assets/x.js': '2' }), TEMPLATE);
    expect(versionOf(one)).toBe(versionOf(same));
    expect(versionOf(one)).not.toBe(versionOf(changed));
    expect(versionOf(one)).toMatch(/^[0-9a-f]{16}$/);
  });

  it('refuses a template that lost the lines it fills in', () => {
    expect(() => serviceWorkerSource(built({ 'index.html': 'a' }), 'self.addEventListener("fetch", () => {});')).toThrow(/VERSION or PRECACHE/);
  });
});
