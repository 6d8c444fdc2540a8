import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

const text = (path: string): string => readFileSync(new URL(`../../../${path}`, import.meta.url), 'utf8');
const scripts = (JSON.parse(text('package.json')) as { scripts: Record<string, string> }).scripts;

describe('deploy recipes', () => {
  it('Netlify builds with the package build script and publishes the folder Vite writes', () => {
    const toml = text('netlify.toml');
    const command = /^\s*command\s*=\s*"([^"]+)"/m.exec(toml)?.[1];
    expect(command).toBe('npm run build');
    expect(scripts.build).toContain('vite build');
    expect(/^\s*publish\s*=\s*"([^"]+)"/m.exec(toml)?.[1]).toBe('dist');
  });

  it('the GitHub Pages workflow installs from the lockfile, builds with the site URL and uploads dist', () => {
    const yml = text('.github/workflows/pages.yml');
    const runs = [...yml.matchAll(/^\s*- run: (.+)$/gm)].map((match) => match[1]!.trim());
    expect(runs.slice(0, 2)).toEqual(['npm ci', 'npm run build']);
    expect(yml).toMatch(/RIPPLET_SITE_URL: \$\{\{ steps\.pages\.outputs\.base_url \}\}/);
    expect(yml).toMatch(/upload-pages-artifact@v\d+\s+with:\s+path: dist\b/);
    expect(runs.some((run) => run.startsWith('npm run docs:api'))).toBe(true);
    expect(scripts['docs:api']).toBeDefined();
  });

  it('public/ ships the .nojekyll a GitHub Pages branch deploy needs for _headers', () => {
    expect(text('public/.nojekyll')).toBe('');
  });
});
