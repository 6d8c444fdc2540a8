import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';

// Layers import only from the ones before them: core ← schemes ← worker ← state ← ui ← main; and core only
// through its public faces, core/index and core/budgets, every limit (its helpers, core/internal among them, are
// not part of them).
// schemes (one module per family and their registry) needs core's masks and is asked by worker, state and ui;
// i18n (the catalog) and text (number and fraction formatting) are leaves that every layer may read.
const corePublic = {
  group: ['**/core/**', '!**/core/index', '!**/core/budgets'],
  message: 'Import core through core/index, its one public entry.',
};
const coreForbidden = ['schemes', 'worker', 'state', 'ui', 'main', 'text', 'i18n'];
const layer = (files, forbidden, message, extra = []) => ({
  files,
  rules: {
    'no-restricted-imports': ['error', {
      patterns: [
        ...forbidden.map((dir) => ({ group: [`**/${dir}/*`, `**/${dir}`], message })),
        ...extra,
        ...(files.includes('src/core/**') ? [] : [corePublic]),
      ],
    }],
  },
});

// core/internal/ is core's floor: it imports only itself (internal/types.ts is its leaf of shared types), never
// core's top level; the public functions above check a mask once (checkMask) and pass a CheckedMask down.
const coreFloor = (files, up) => ({
  files,
  rules: {
    'no-restricted-imports': ['error', {
      patterns: [
        ...coreForbidden.map((dir) => ({ group: [`**/${dir}/*`, `**/${dir}`], message: 'core is pure math: it imports nothing from the other layers.' })),
        { group: [up], message: "core/internal/ is core's floor: it imports nothing from core's top level (shared types live in internal/types.ts)." },
      ],
    }],
  },
});

// A family is named only in its own module: generic code asks src/schemes (registry.ts) and never a family's name.
const familyLiteral = /^(bspline|pitolli|gpp|gpp-l|custom|fourpoint)$/;
const familyLiterals = [
  { selector: `Literal[value=${familyLiteral}]`, message: 'No family name outside src/schemes: ask the registry (familyOf(scheme)…).' },
  { selector: `TemplateElement[value.raw=${familyLiteral}]`, message: 'No family name outside src/schemes: ask the registry.' },
];

const unsafeHtml = [
  { selector: "AssignmentExpression[left.property.name='innerHTML']", message: 'No innerHTML: build nodes with d3-selection or the DOM.' },
  { selector: "AssignmentExpression[left.property.name='outerHTML']", message: 'No outerHTML.' },
  { selector: "CallExpression[callee.property.name='insertAdjacentHTML']", message: 'No insertAdjacentHTML.' },
  { selector: "CallExpression[callee.property.name='html']", message: 'No selection.html(): it parses markup.' },
  { selector: "MemberExpression[object.name='document'][property.name='write']", message: 'No document.write.' },
];

export default tseslint.config(
  { ignores: ['dist/**', 'lib/**', 'node_modules/**', 'test-results/**', 'playwright-report/**'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      'no-eval': 'error',
      'no-implied-eval': 'error',
      'no-new-func': 'error',
      'no-restricted-syntax': ['error', ...unsafeHtml],
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
    },
  },
  // The service worker runs in its own global scope: caches, clients, skipWaiting.
  { files: ['src/offline/serviceWorker.js'], languageOptions: { globals: { ...globals.serviceworker } } },
  {
    files: ['src/**/*.ts'],
    ignores: ['src/schemes/**'],
    rules: { 'no-restricted-syntax': ['error', ...unsafeHtml, ...familyLiterals] },
  },
  layer(['src/core/**'], coreForbidden, 'core is pure math: it imports nothing from the other layers.'),
  coreFloor(['src/core/internal/*.ts'], '../*'),
  coreFloor(['src/core/internal/generated/**'], '../../*'),
  layer(['src/text/**'], ['core', 'schemes', 'worker', 'state', 'ui', 'main', 'i18n'], 'text formats numbers: a leaf that every layer may read.'),
  layer(['src/schemes/**'], ['worker', 'state', 'ui', 'main'], 'schemes imports only from core (and the i18n and text leaves).'),
  layer(['src/i18n/**'], ['core', 'text', 'worker', 'state', 'ui', 'main'], 'i18n is the message catalog: a leaf that every layer may read.'),
  {
    files: ['src/core/**', 'src/state/**'],
    rules: {
      'no-restricted-globals': ['error',
        ...['window', 'document', 'self', 'postMessage', 'navigator', 'location', 'requestAnimationFrame'].map((name) => ({
          name, message: 'core and state are pure: no DOM or worker globals (pass what they need as arguments).',
        })),
      ],
    },
  },
  layer(['src/worker/**'], ['state', 'ui', 'main'], 'worker imports only from core and schemes.'),
  layer(['src/state/**'], ['ui', 'main'], 'state imports only from core, schemes and worker.', [
    { group: ['**/worker/*', '**/worker'], allowTypeImports: true, message: 'state imports only types from the worker: the frame plan is state, the computing is the worker\'s.' },
  ]),
  layer(['src/ui/**'], ['main'], 'ui never imports main.'),
  layer(['src/main.ts'], [], ''),
  {
    files: ['tests/e2e/**'],
    rules: {
      'no-restricted-properties': ['error', { property: 'waitForTimeout', message: 'Poll for a condition (expect.poll, waitForFunction, settled()) instead of sleeping.' }],
    },
  },
);
