// What a bundler keeps of the package for one import: limitPoints alone must not bring the curve through the end
// points (the blending B-basis, its clamped B-splines and total positivity), which only curvePoints' ends need.
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { build } from 'vite';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const END_INTERPOLATION = ['openCurveEPI.ts', 'bbasis.ts', 'blendingCurve.ts', 'clampedBSpline.ts', 'totalPositivity.ts'];

/** The minified bundle of `import { name } from src/core`, its gzip size and the modules in it. */
async function bundleOf(name, folder) {
  const entry = join(folder, `${name}.js`);
  writeFileSync(entry, `export { ${name} } from ${JSON.stringify(join(root, 'src/core/index.ts'))};\n`);
  const output = await build({
    configFile: false, logLevel: 'silent', root: folder,
    build: { write: false, target: 'es2022', minify: true, lib: { entry, formats: ['es'], fileName: name } },
  });
  const chunk = (Array.isArray(output) ? output[0] : output).output.find((file) => file.type === 'chunk');
  return { gzip: gzipSync(chunk.code, { level: 9 }).length, modules: chunk.moduleIds.map((id) => id.split('/').pop()) };
}

test('limitPoints alone bundles none of the end interpolation, and bsplineMask alone stays small', { timeout: 120_000 }, async () => {
  const folder = mkdtempSync(join(tmpdir(), 'ripplet-shake-'));
  try {
    const limit = await bundleOf('limitPoints', folder);
    const mask = await bundleOf('bsplineMask', folder);
    const curve = await bundleOf('curvePoints', folder);
    console.log(`gzip: limitPoints ${limit.gzip} B, bsplineMask ${mask.gzip} B, curvePoints ${curve.gzip} B`);
    assert.deepEqual(limit.modules.filter((m) => END_INTERPOLATION.includes(m)), [], 'limitPoints pulls in no end interpolation');
    assert.ok(curve.modules.includes('openCurveEPI.ts'), 'curvePoints, with its ends option, does');
    // The subdivision kernels are most of limitPoints (about 10 KB); the end interpolation would add about 8 KB.
    assert.ok(limit.gzip < 12_000, `limitPoints alone is ${limit.gzip} B gzip`);
    assert.ok(limit.gzip < curve.gzip - 4_000, 'limitPoints is well under curvePoints');
    assert.ok(mask.gzip < 1_500, `bsplineMask alone is ${mask.gzip} B gzip`);
  } finally {
    rmSync(folder, { recursive: true, force: true });
  }
});
