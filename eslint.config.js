import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';

// Layers import only from the ones before them: core ← worker, state ← ui ← main; and core only
// through its public face, core/index (its helpers, core/internal among them, are not part of it).
const corePublic = {
  group: ['**/core/**', '!**/core/index'],
  message: 'Import core through core/index, its one public entry.',
};
const layer = (files, forbidden, message) => ({
  files,
  rules: {
    'no-restricted-imports': ['error', {
      patterns: [
        ...forbidden.map((dir) => ({ group: [`**/${dir}/*`, `**/${dir}`], message })),
        ...(files.includes('src/core/**') ? [] : [corePublic]),
      ],
    }],
  },
});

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
  layer(['src/core/**'], ['worker', 'state', 'ui', 'main'], 'core is pure math: it imports nothing from the other layers.'),
  layer(['src/i18n/**'], ['core', 'worker', 'state', 'ui', 'main'], 'i18n is the message catalog: a leaf that every layer may read.'),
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
  layer(['src/worker/**'], ['state', 'ui', 'main'], 'worker imports only from core.'),
  layer(['src/state/**'], ['ui', 'main'], 'state imports only from core and worker.'),
  layer(['src/ui/**'], ['main'], 'ui never imports main.'),
  layer(['src/main.ts'], [], ''),
  {
    files: ['tests/e2e/**'],
    rules: {
      'no-restricted-properties': ['error', { property: 'waitForTimeout', message: 'Poll for a condition (expect.poll, waitForFunction, settled()) instead of sleeping.' }],
    },
  },
);
