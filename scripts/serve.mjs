// A tiny static server for the built dist/, mounted under a sub-path so e2e tests
// catch absolute asset URLs that would break on a real static host.
// Usage: node scripts/serve.mjs [--port 4173] [--base /some/sub/path/ripplet/] [--root dist] [--gzip]
// --gzip compresses text answers for clients that accept it, as real static hosts do (bench/lighthouse.ts).
// --hide a,b answers 404 for those file names, as Cloudflare Pages does for _headers (tests/e2e/offline.spec.ts).
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { existsSync, readFileSync } from 'node:fs';
import { extname, join, resolve, sep } from 'node:path';
import { gzipSync } from 'node:zlib';

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.ico': 'image/x-icon',
  '.json': 'application/json; charset=utf-8',
  '.webmanifest': 'application/manifest+json',
  '.wasm': 'application/wasm',
  '.txt': 'text/plain; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
};

// Used only when dist/index.html carries no CSP meta of its own.
const FALLBACK_CSP =
  "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:; worker-src 'self'; connect-src 'self'; object-src 'none'; base-uri 'self'";

/** Returns the value following `--name` on the command line, or undefined. */
function option(name) {
  const i = process.argv.indexOf(`--${name}`);
  return i >= 0 ? process.argv[i + 1] : undefined;
}

/** Reads the content of index.html's Content-Security-Policy meta tag, if it has one. */
function cspOf(indexFile) {
  if (!existsSync(indexFile)) return FALLBACK_CSP;
  const html = readFileSync(indexFile, 'utf8');
  for (const tag of html.match(/<meta\b[^>]*>/gi) ?? []) {
    if (!/http-equiv\s*=\s*["']content-security-policy["']/i.test(tag)) continue;
    const content = /content\s*=\s*"([^"]*)"|content\s*=\s*'([^']*)'/i.exec(tag);
    if (content) return (content[1] ?? content[2]).replace(/&quot;/g, '"').replace(/&#39;/g, "'").replace(/&amp;/g, '&');
  }
  return FALLBACK_CSP;
}

const port = Number(option('port') ?? process.env.PORT ?? 4173);
if (!Number.isInteger(port) || port < 1 || port > 65535) {
  console.error(`--port must be an integer in 1..65535, got ${option('port') ?? process.env.PORT}`);
  process.exit(1);
}
const base = `/${(option('base') ?? '/some/sub/path/ripplet/').replace(/^\/+|\/+$/g, '')}/`.replace(/^\/\/$/, '/');
const root = resolve(option('root') ?? 'dist');
const gzip = process.argv.includes('--gzip');
const hidden = new Set((option('hide') ?? '').split(',').filter(Boolean));
const COMPRESSIBLE = /^(text\/|application\/(json|manifest\+json|wasm)|image\/svg)/;

/** Sends a short plain-text response. */
function sendText(response, status, text, headers = {}) {
  response.writeHead(status, { 'Content-Type': 'text/plain; charset=utf-8', ...headers });
  response.end(text);
}

/** Maps a URL path under the base to a file inside root, or null if it escapes root. */
function fileFor(pathname) {
  let relative;
  try {
    relative = decodeURIComponent(pathname.slice(base.length));
  } catch {
    return null;
  }
  if (relative.includes('\0')) return null;
  const file = resolve(root, `.${sep}${relative}`);
  return file === root || file.startsWith(root + sep) ? file : null;
}

const server = createServer(async (request, response) => {
  if (request.method !== 'GET' && request.method !== 'HEAD') {
    return sendText(response, 405, 'Method not allowed', { Allow: 'GET, HEAD' });
  }
  const url = new URL(request.url ?? '/', 'http://localhost');
  if (`${url.pathname}/` === base) {
    return sendText(response, 301, 'Moved', { Location: base + url.search });
  }
  if (!url.pathname.startsWith(base)) return sendText(response, 404, 'Not found');

  let file = fileFor(url.pathname);
  if (file === null || hidden.has(url.pathname.split('/').pop())) return sendText(response, 404, 'Not found');
  try {
    if ((await stat(file)).isDirectory()) file = join(file, 'index.html');
    const type = MIME[extname(file).toLowerCase()] ?? 'application/octet-stream';
    const raw = await readFile(file);
    const compress = gzip && COMPRESSIBLE.test(type) && /\bgzip\b/.test(request.headers['accept-encoding'] ?? '');
    const body = compress ? gzipSync(raw, { level: 9 }) : raw;
    response.writeHead(200, {
      'Content-Type': type,
      'Content-Length': body.length,
      ...(compress ? { 'Content-Encoding': 'gzip' } : {}),
      ...(gzip ? { Vary: 'Accept-Encoding' } : {}),
      'Content-Security-Policy': cspOf(join(root, 'index.html')),
      'X-Content-Type-Options': 'nosniff',
      'Cache-Control': 'no-cache',
    });
    response.end(request.method === 'HEAD' ? undefined : body);
  } catch {
    sendText(response, 404, 'Not found');
  }
});

server.listen(port, '127.0.0.1', () => {
  console.log(`Serving ${root} at http://127.0.0.1:${port}${base}`);
});
