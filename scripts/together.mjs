// `node scripts/together.mjs a b …`: runs the npm scripts a, b, … at once and fails if any fails. Each one's
// output is printed whole when it ends, so that two reports do not interleave. For single-threaded steps (tsc,
// ESLint) that would otherwise leave one of two cores idle.
import { spawn } from 'node:child_process';

const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm';
const names = process.argv.slice(2);
const started = performance.now();

const results = await Promise.all(names.map((name) => new Promise((resolve) => {
  const child = spawn(npm, ['run', '--silent', name], { stdio: ['ignore', 'pipe', 'pipe'], shell: process.platform === 'win32' });
  const output = [];
  child.stdout.on('data', (chunk) => output.push(chunk));
  child.stderr.on('data', (chunk) => output.push(chunk));
  child.on('close', (code, signal) => {
    const seconds = ((performance.now() - started) / 1000).toFixed(1);
    process.stdout.write(Buffer.concat(output));
    console.log(`${name}: ${code === 0 ? 'passed' : `failed (${code ?? signal})`} after ${seconds} s`);
    resolve(code === 0);
  });
})));
process.exit(results.every(Boolean) ? 0 : 1);
