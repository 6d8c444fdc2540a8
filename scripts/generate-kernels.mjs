// Writes the written-out kernels of src/core/internal/generated/ from one template: a fixed dot product of a few taps
// with a window of the last inputs, carried in locals so that each input is read once.
//
//   node scripts/generate-kernels.mjs          writes the files
//   node scripts/generate-kernels.mjs --check  exits 1, naming them, if any file differs from what it would write
//
// Every sum runs from tap 0 up and starts at +0, as in (20): 0 + w0·v0 + w1·v1 + …, so the generated
// kernels give the very same doubles as the plain loops (tests/unit/core/kernelSpeedPaths.test.ts).
import { mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const DILATIONS = [2, 3];
/** Mask lengths written out for dilation M and phases of widths W in `widths`: M(W − 1) + 1 … M·W taps each. */
const maskLengths = (M, widths) => widths.flatMap((W) => Array.from({ length: M }, (_, i) => M * (W - 1) + 1 + i));
/** The written-out steps go to two files per dilation and kind, to keep each one short. */
const GROUPS = [{ suffix: '', widths: [2, 3] }, { suffix: 'Wide', widths: [4, 5] }];
const stepsName = (kind, M, group) => [kind, group.suffix, 'steps', M].filter((part) => part !== '').join('_').toUpperCase();
const RULE_TAPS = [1, 2, 3, 4, 5];
const DESCENDING_TAPS = [1, 2, 3, 4];
const PHASE_NAMES = 'abc';

// ---- The template: a window, a dot product over it, and the shift that moves it on. -------------------

/** `0 + w0 * v(0) + w1 * v(1) + …` for taps 0 … taps−1: weight t times window entry t. */
const dot = (taps, weight, value) => ['0', ...Array.from({ length: taps }, (_, t) => `${weight(t)} * ${value(t)}`)].join(' + ');

/** `w0 = w[…]!, w1 = w[…]!, …`: the weights, read once before the loop. */
const weights = (taps, name, index) => Array.from({ length: taps }, (_, t) => `${name(t)} = w[${index(t)}]!`).join(', ');

/** Window entries k = last … first (down, so that none is overwritten before it is read) take `value(k)`. */
const shift = (lanes, first, last, value) => {
  const moves = [];
  for (let k = last; k >= first; k--) for (const v of lanes) moves.push(`${v}${k} = ${value(v, k)};`);
  return moves.length === 0 ? null : moves.join(' ');
};

/** An index as code: `s - 4`, `s + 1` or `s`. */
const offset = (base, delta) => (delta === 0 ? base : delta > 0 ? `${base} + ${delta}` : `${base} - ${-delta}`);

/** An index inside a loop: `(s + 4) | 0`, so that V8 adds in int32 without an overflow check (indices stay below 2^31). */
const index = (base, delta) => (delta === 0 ? base : `(${offset(base, delta)}) | 0`);

/** `n * name`, or `name` for n = 1. */
const times = (n, name) => (n === 1 ? name : `${n} * ${name}`);

const lines = (indent, list) => list.filter((line) => line !== null).map((line) => `${' '.repeat(indent)}${line}`).join('\n');

// ---- Interior steps: M phases, two blocks a turn (planarSteps.ts, scalarSteps.ts). ---------------------

/**
 * Outputs Mq … Mq + M − 1 for q in [from, to), two blocks a turn, for a mask of `length` taps: phase p has
 * the taps a_(p+Mt), ⌈(length − p)/M⌉ of them. Block q reads inputs q, q − 1, …, q − W + 1 (window entries
 * 0 … W − 1); the next block the same window moved on by one, whose newest input is `X` (`u` for numbers).
 * `lanes` is ['x', 'y'] for planar points, ['v'] for numbers.
 */
function interiorStep(M, length, lanes) {
  const dim = lanes.length;
  const taps = (p) => Math.ceil((length - p) / M);
  const W = taps(0);
  const phase = (p) => (t) => `${PHASE_NAMES[p]}${t}`;
  const newest = (v) => (dim === 1 ? 'u' : v.toUpperCase());
  const entry = (v, k) => (k < 0 ? newest(v) : `${v}${k}`);
  const preload = [];
  for (let k = 1; k < W; k++) lanes.forEach((v, lane) => preload.push(`${v}${k} = d[${offset(times(dim, 'from'), lane - dim * k)}]!`));
  const outputs = [];
  for (const block of [0, 1]) {
    for (let p = 0; p < M; p++) {
      lanes.forEach((v, lane) => {
        outputs.push(`out[${index('o', dim * (block * M + p) + lane)}] = ${dot(taps(p), phase(p), (t) => entry(v, t - block))};`);
      });
    }
  }
  const reads = [...lanes.map((v, lane) => `${v}0 = d[${index('s', lane)}]!`), ...lanes.map((v, lane) => `${newest(v)} = d[${index('s', dim + lane)}]!`)];
  const counts = Array.from({ length: M }, (_, p) => taps(p));
  return `/** M = ${M}, ${length} taps: phases of ${counts.join(', ')}. */
function ${dim === 1 ? 'scalar' : 'planar'}${M}x${length}({ data: d, phases, from, to, out }: InteriorRun): void {
${lines(2, [
    'const w = phases.weights;',
    ...Array.from({ length: M }, (_, p) => `const ${weights(taps(p), phase(p), (t) => p * W + t)};`),
    preload.length === 0 ? null : `let ${preload.join(', ')};`,
    `for (let s = ${times(dim, 'from')}, o = ${dim * M} * from, end = ${times(dim, 'to')}; s < end; s = ${index('s', 2 * dim)}, o = ${index('o', 2 * dim * M)}) {`,
  ])}
${lines(4, [
    `const ${reads.join(', ')};`,
    ...outputs,
    shift(lanes, 1, W - 1, (v, k) => entry(v, k - 2)),
  ])}
  }
}`;
}

function interiorFile(kind, lanes, M, group) {
  const title = kind === 'planar' ? 'planar points' : 'a sequence of numbers (dim 1)';
  const lengths = maskLengths(M, group.widths);
  const steps = lengths.map((length) => interiorStep(M, length, lanes));
  const name = stepsName(kind, M, group);
  return `${HEADER}import type { InteriorRun, InteriorStep } from '../phases';

// One step of (20) with M = ${M} on ${title}, for masks of ${lengths[0]} … ${lengths[lengths.length - 1]} taps, written out in full: each
// output of block q is one fixed dot product over a window of the last inputs, carried in locals, so that
// each input is read once and the output is written in order; two blocks a turn halve the loop's own cost.

/** The written-out steps, indexed by the mask's length. */
export const ${name}: Readonly<Record<number, InteriorStep>> = {
${lengths.map((length) => `  ${length}: ${kind}${M}x${length},`).join('\n')}
};

${steps.join('\n\n')}
`;
}

function stepsIndexFile() {
  const name = stepsName;
  const imports = DILATIONS.flatMap((M) => ['planar', 'scalar'].flatMap((kind) => GROUPS.map((group) => `import { ${name(kind, M, group)} } from './${kind}${group.suffix}Steps${M}';`)));
  const table = (kind) => DILATIONS.map((M) => `  ${M}: { ${GROUPS.map((group) => `...${name(kind, M, group)}`).join(', ')} },`).join('\n');
  return `${HEADER}import type { InteriorStep } from '../phases';
${imports.join('\n')}

const PLANAR: Readonly<Record<number, Readonly<Record<number, InteriorStep>>>> = {
${table('planar')}
};

const SCALAR: Readonly<Record<number, Readonly<Record<number, InteriorStep>>>> = {
${table('scalar')}
};

/** The written-out interior step for dilation M and a mask of \`length\` taps on planar points, if there is one. */
export function planarInteriorStep(M: number, length: number): InteriorStep | undefined {
  return PLANAR[M]?.[length];
}

/** The same on a sequence of numbers. */
export function scalarInteriorStep(M: number, length: number): InteriorStep | undefined {
  return SCALAR[M]?.[length];
}
`;
}

// ---- Phase rules: one phase of any dilation (phaseRules.ts falls back on these). ------------------------

/** One phase of `taps` taps: out[o] = Σ_t w_(base+t) · input_(s − t), s stepping by one input (`stride` numbers), o by `step`. */
function phaseRule(taps, lanes) {
  const dim = lanes.length;
  const stride = dim === 1 ? 'stride' : String(dim);
  const back = (k, lane) => (dim === 1 ? `from - ${times(k, 'stride')}` : offset('from', lane - dim * k));
  const preload = [];
  for (let k = 1; k < taps; k++) lanes.forEach((v, lane) => preload.push(`${v}${k} = d[${back(k, lane)}]!`));
  const fields = ['data: d', 'weights: w', 'base', 'from', 'end', ...(dim === 1 ? ['stride'] : []), 'at', 'step', 'out'];
  return lines(2, [
    `({ ${fields.join(', ')} }) => {`,
    `  const ${weights(taps, (t) => `w${t}`, (t) => offset('base', t))};`,
    preload.length === 0 ? null : `  let ${preload.join(', ')};`,
    `  for (let s = from, o = at; s < end; s = (s + ${stride}) | 0, o = (o + step) | 0) {`,
    `    const ${lanes.map((v, lane) => `${v}0 = d[${index('s', lane)}]!`).join(', ')};`,
    ...lanes.map((v, lane) => `    out[${index('o', lane)}] = ${dot(taps, (t) => `w${t}`, (t) => `${v}${t}`)};`),
    shift(lanes, 1, taps - 1, (v, k) => `${v}${k - 1}`) === null ? null : `    ${shift(lanes, 1, taps - 1, (v, k) => `${v}${k - 1}`)}`,
    '  }',
    '},',
  ]);
}

function rulesFile() {
  const table = (lanes) => ['  undefined,', ...RULE_TAPS.map((taps) => phaseRule(taps, lanes))].join('\n');
  return `${HEADER}import type { PlanarRule, ScalarRule } from '../phaseRules';

// One phase of a step of (20) with 1 … 5 taps written out, indexed by the tap count: each output is one
// fixed dot product over a window of the last inputs, carried in locals, so that each input is read once.

/** Planar rules written out for 1 … 5 taps. */
export const PLANAR_RULES: readonly (PlanarRule | undefined)[] = [
${table(['x', 'y'])}
];

/** One-component rules written out for 1 … 5 taps. */
export const SCALAR_RULES: readonly (ScalarRule | undefined)[] = [
${table(['v'])}
];
`;
}

// ---- Descending rules: the limit stencil in place, from the top down, and the grid alongside (refinable.ts).

/**
 * How a rule writes x_j = j / M^level: by exact steps down from top · 2^−p when M^level = 2^p (each step and
 * product is exact, so these are the same doubles), or as the quotient, rounded once, for any other M.
 */
const GRIDS = {
  steps: { preload: ['const step = 1 / grid;', 'let t = top * step;'], value: () => 't; t -= step;', name: 'DYADIC' },
  quotients: { preload: [], value: (j) => `${j} / grid;`, name: 'QUOTIENT' },
};

/**
 * s_j ← Σ_t w_t s_(j−lo−t) and x_j ← j / M^level for j from `top` down, two values a turn; each sum reads only
 * entries of s not yet replaced. The divisions of a quotient grid overlap the sums' multiply-adds.
 */
function descendingRule(taps, grid) {
  const preload = Array.from({ length: taps - 1 }, (_, k) => `v${k} = s[${offset('top - lo', -k)}]!`);
  const { preload: gridPreload, value } = GRIDS[grid];
  return lines(2, [
    '({ s, w, lo, top, bottom, x, grid }) => {',
    `  const ${weights(taps, (t) => `w${t}`, (t) => String(t))};`,
    preload.length === 0 ? null : `  let ${preload.join(', ')};`,
    ...gridPreload.map((line) => `  ${line}`),
    '  for (let j = top; j > bottom; j = (j - 2) | 0) {',
    `    const ${[taps - 1, taps].map((k) => `v${k} = s[${index('j - lo', -k)}]!`).join(', ')};`,
    `    s[j] = ${dot(taps, (t) => `w${t}`, (t) => `v${t}`)};`,
    `    x[j] = ${value('j')}`,
    `    s[${index('j', -1)}] = ${dot(taps, (t) => `w${t}`, (t) => `v${t + 1}`)};`,
    `    x[${index('j', -1)}] = ${value('(j - 1)')}`,
    taps > 1 ? `    ${Array.from({ length: taps - 1 }, (_, k) => `v${k} = v${k + 2};`).join(' ')}` : null,
    '  }',
    '},',
  ]);
}

function descendingFile() {
  const table = (grid) => `/** The rules written out for 1 … 4 taps, indexed by the tap count, for M^level = 2^p. */
export const ${GRIDS[grid].name}_DESCENDING_RULES: readonly (DescendingRule | undefined)[] = [
  undefined,
${DESCENDING_TAPS.map((taps) => descendingRule(taps, grid)).join('\n')}
];`;
  return `${HEADER}import type { DescendingRule } from '../descendingRun';

${table('steps')}

${table('quotients').replace('for M^level = 2^p', 'for any other M')}
`;
}

// ---- Files. --------------------------------------------------------------------------------------------

const HEADER = '// Generated by scripts/generate-kernels.mjs from its template: edit that, then run `npm run kernels`.\n';

export const FILES = {
  'src/core/internal/generated/interiorSteps.ts': stepsIndexFile,
  ...Object.fromEntries(DILATIONS.flatMap((M) => GROUPS.flatMap((group) => [
    [`src/core/internal/generated/planar${group.suffix}Steps${M}.ts`, () => interiorFile('planar', ['x', 'y'], M, group)],
    [`src/core/internal/generated/scalar${group.suffix}Steps${M}.ts`, () => interiorFile('scalar', ['v'], M, group)],
  ]))),
  'src/core/internal/generated/unrolledRules.ts': rulesFile,
  'src/core/internal/generated/descendingRules.ts': descendingFile,
};

const GENERATED = 'src/core/internal/generated/';
const check = process.argv.includes('--check');
const stale = [];
mkdirSync(`${ROOT}${GENERATED}`, { recursive: true });
// The folder holds generated code only: a file there that the template does not write is stale too.
for (const name of readdirSync(`${ROOT}${GENERATED}`)) {
  if (!(`${GENERATED}${name}` in FILES)) stale.push(`${GENERATED}${name} (not generated)`);
}
for (const [path, generate] of Object.entries(FILES)) {
  const text = generate();
  const file = `${ROOT}${path}`;
  let current = null;
  try {
    current = readFileSync(file, 'utf8');
  } catch {
    // A missing file is stale.
  }
  if (current === text) continue;
  if (check) stale.push(path);
  else writeFileSync(file, text);
}
if (stale.length > 0) {
  console.error(`Generated kernels are stale: ${stale.join(', ')}. Run \`npm run kernels\` and commit the result.`);
  process.exit(1);
}
