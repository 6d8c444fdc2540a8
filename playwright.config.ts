import { defineConfig } from '@playwright/test';

// Served from a sub-path so that any absolute asset URL in the build fails a test.
// RIPPLET_PORT and RIPPLET_DIST let several checkouts or builds be tested side by side.
const port = Number(process.env.RIPPLET_PORT ?? 4173);
const root = process.env.RIPPLET_DIST ?? 'dist';
const baseURL = `http://127.0.0.1:${port}/some/sub/path/ripplet/`;
const ci = Boolean(process.env.CI);
// Two workers share the machine's two cores, test by test rather than file by file, so that neither waits at the
// end on the other's last long file; the specs that time frames or count long tasks run alone, after them (npm run
// test:e2e runs the projects one after the other).
const workers = Number(process.env.RIPPLET_E2E_WORKERS ?? 2);
const TIMED = ['**/nextFrame.spec.ts', '**/randomSession.spec.ts', '**/filesTruth.spec.ts', '**/hostileSvg.spec.ts'];
// Pictures for the README and docs/ (npm run docs:images), not checks: every mode they show is tested elsewhere.
const PICTURES = ['**/screenshot.spec.ts', '**/modeScreenshots.spec.ts'];

// What Playwright's chromiumSwitches.ts disables (Playwright 1.66).
const PLAYWRIGHT_DISABLED_FEATURES = [
  'AvoidUnnecessaryBeforeUnloadCheckSync', 'DestroyProfileOnBrowserClose', 'HttpsUpgrades', 'HttpsFirstBalancedModeAutoEnable',
  'LensOverlay', 'MediaRouter', 'PaintHolding', 'SuppressFullscreenFromUnfocusedView', 'ThirdPartyStoragePartitioning',
  'AvoidCorsURLLoaderRestartOnRedirect', 'TcpPortRandomizationWin', 'OptimizationHints', 'NetworkTimeServiceQuerying', 'AimEnabled',
  'PreconnectToSearch', 'msForceBrowserSignIn', 'msEdgeUpdateLaunchServicesPreferredVersion',
];

// Playwright cannot download its own browser here: it drives Debian's chromium package.
const executablePath = process.env.CHROMIUM_PATH || '/usr/bin/chromium';
const args = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--no-first-run',
  '--disable-sync',
  // Each page's window preloads two omnibox pop-ups, each in a renderer of its own: a quarter of the suite's CPU,
  // for an address bar that headless never shows. A second --disable-features replaces Playwright's own (1.66),
  // so its list comes first.
  `--disable-features=${[...PLAYWRIGHT_DISABLED_FEATURES, 'WebUIOmniboxPopup', 'WebUIOmniboxAimPopup'].join(',')}`,
];

export default defineConfig({
  testDir: 'tests/e2e',
  fullyParallel: true,
  workers,
  projects: [
    { name: 'e2e', testIgnore: [...TIMED, ...PICTURES] },
    { name: 'timed', testMatch: TIMED, workers: 1 },
    { name: 'pictures', testMatch: PICTURES },
  ],
  retries: ci ? 1 : 0,
  forbidOnly: ci,
  timeout: 30_000,
  expect: { timeout: 10_000 },
  reporter: 'list',
  use: {
    browserName: 'chromium',
    baseURL,
    viewport: { width: 1280, height: 800 },
    screenshot: 'only-on-failure',
    trace: 'on-first-retry',
    launchOptions: { executablePath, args },
    // Each test's fresh context would install the service worker, which fetches the whole build into its cache
    // while the test runs; the specs about offline use and deploys allow it (test.use).
    serviceWorkers: 'block',
  },
  webServer: {
    // Serves the built dist/: the test command builds first.
    command: `node scripts/serve.mjs --port ${port} --root ${root}`,
    url: baseURL,
    reuseExistingServer: !ci,
    timeout: 30_000,
  },
});
