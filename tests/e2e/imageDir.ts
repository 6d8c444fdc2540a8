import { fileURLToPath } from 'node:url';

/**
 * Where the README's images go. A test run writes them under test-results/, never over the tracked files in docs/;
 * `npm run docs:images` sets RIPPLET_DOCS_IMAGES=docs to refresh those.
 */
export function imageDir(sub: string): string {
  const root = process.env.RIPPLET_DOCS_IMAGES ?? 'test-results/docs-images';
  const base = new URL(`../../${root.replace(/\/?$/, '/')}`, import.meta.url);
  return fileURLToPath(new URL(sub, base));
}
